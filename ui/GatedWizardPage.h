#pragma once
/// @file GatedWizardPage.h
/// A wizard page whose Next/Finish follows a predicate (the calibration and identification
/// wizards). GUI thread only.

#include <QWizardPage>
#include <functional>
#include <utility>

namespace softcpm {

class GatedWizardPage final : public QWizardPage {
public:
    explicit GatedWizardPage(std::function<bool()> complete) : m_complete(std::move(complete)) {}
    bool isComplete() const override { return m_complete(); }
    /// Re-reads the predicate (Next/Finish enabled or not).
    void refresh() { emit completeChanged(); }

    /// refresh() on @p page when it is a GatedWizardPage.
    static void refresh(QWizardPage* page) {
        if (auto* gated = dynamic_cast<GatedWizardPage*>(page)) {
            gated->refresh();
        }
    }

private:
    std::function<bool()> m_complete;
};

}  // namespace softcpm
