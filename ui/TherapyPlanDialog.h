#pragma once
/// @file TherapyPlanDialog.h
/// Sets the therapy plan of one prescription (ui/records/TherapyPlan.h): start and goal range
/// and speed, the steps per session, and when to hold. Save stores it through the RecordStore,
/// which refuses a plan that would leave the prescription with a message naming the field and
/// the limit; the message is shown in the dialog and nothing is stored.

#include <QDialog>
#include <optional>

#include "ui/records/RecordTypes.h"

class QCheckBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;

namespace softcpm {

class RecordStore;

/// GUI thread only.
class TherapyPlanDialog final : public QDialog {
    Q_OBJECT

public:
    /// Shows @p prescription's plan when it has one, else a plan from the middle of its range
    /// to its full range and maximum speed.
    TherapyPlanDialog(RecordStore& store, const User& user, const Prescription& prescription,
                      QWidget* parent = nullptr);

    /// The plan in the fields.
    TherapyPlan plan() const;
    /// Fills the fields from @p plan.
    void setPlan(const TherapyPlan& plan);
    /// Stores the plan; false with the reason shown (error()) when refused.
    bool save();
    /// The message of the last refusal (empty after a successful save).
    QString error() const;

private:
    void accept() override;

    RecordStore& m_store;
    User m_user;
    Prescription m_prescription;
    qint64 m_planId = 0;
    QLabel* m_prescriptionText = nullptr;
    QDoubleSpinBox* m_startLower = nullptr;
    QDoubleSpinBox* m_startUpper = nullptr;
    QDoubleSpinBox* m_startSpeed = nullptr;
    QDoubleSpinBox* m_goalLower = nullptr;
    QDoubleSpinBox* m_goalUpper = nullptr;
    QDoubleSpinBox* m_goalSpeed = nullptr;
    QDoubleSpinBox* m_rangeStep = nullptr;
    QDoubleSpinBox* m_speedStep = nullptr;
    QCheckBox* m_holdReverse = nullptr;
    QCheckBox* m_holdPatientStop = nullptr;
    QCheckBox* m_holdIncomplete = nullptr;
    QLabel* m_error = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
};

}  // namespace softcpm
