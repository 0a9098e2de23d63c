#pragma once
/// @file TuningPanel.h
/// The engineer's gain editor: every parameter of the chosen controller with its unit, allowed
/// range, whether it can change live, and a tooltip that says what it does. Changes are applied
/// live to the running session (bounded, at a tick boundary, audited), or kept for the next
/// session, reverted, reset to the defaults, or saved and loaded as named gain sets. With an
/// identified model, the predicted margins of the edited values are shown, and a change that
/// leaves less than 20 deg of phase margin is flagged before it is applied (the engineer must
/// confirm; the confirmation is audited; ui/MarginWarning.h).
///
/// GUI thread only.

#include <QJsonObject>
#include <QString>
#include <QWidget>
#include <map>
#include <vector>

#include "core/ParameterSpec.h"

class QAbstractSpinBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace softcpm {

class AppContext;

class TuningPanel final : public QWidget {
    Q_OBJECT

public:
    explicit TuningPanel(AppContext& context, QWidget* parent = nullptr);

    /// The controller whose parameters are shown. GUI thread.
    QString controllerKind() const;
    /// Shows the parameters of @p kind (one of the factory's kinds). GUI thread.
    void setControllerKind(const QString& kind);

    /// The value in the editor of @p name (NaN for an unknown name). GUI thread.
    double editedValue(const QString& name) const;
    /// Puts @p value into the editor of @p name (bounded to its range, like typing). GUI thread.
    void setEditedValue(const QString& name, double value);
    /// The value in effect (running session, else the next session's). GUI thread.
    double valueInEffect(const QString& name) const;
    /// True when the editor differs from the value in effect (the row is highlighted).
    bool isPending(const QString& name) const;
    /// True when any editor differs from the value in effect.
    bool anyPending() const;
    /// The last message shown (refusals, what was applied). GUI thread.
    QString statusText() const;
    /// What the loop model of the identified machine predicts for the edited values (phase
    /// and gain margin), or that no model is known. GUI thread.
    QString predictedMarginsText() const;

    /// The buttons' actions, for the buttons and tests. GUI thread.
    void applyLive();
    void useForNextSession();
    void revert();
    void restoreDefaults();
    /// Saves the edited values as gain set @p name. False with the reason in statusText().
    bool saveGainSet(const QString& name);
    /// Loads the gain set @p name of the current kind into the editors (pending until applied).
    bool loadGainSet(const QString& name);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void rebuildTable();
    void refreshInEffect();
    void refreshHighlight();
    void refreshEnabled();
    void refreshGainSets();
    void refreshPredictedMargins();
    void showStatus(const QString& text, bool error);
    int rowOf(const QString& name) const;
    std::map<QString, double> editedValues() const;

    AppContext& m_context;
    std::vector<ParameterSpec> m_specs;
    std::vector<QAbstractSpinBox*> m_editors;  ///< one per row of m_specs
    std::map<QString, double> m_inEffect;
    std::map<QString, double> m_appliedLive;  ///< live changes in effect, from the engine's events
    QString m_loadedSetName;                  ///< the set whose values are in the editors
    bool m_statusIsError = false;

    QLabel* m_kindLabel = nullptr;
    QComboBox* m_kindCombo = nullptr;
    QLabel* m_roleLabel = nullptr;
    QTableWidget* m_table = nullptr;
    QPushButton* m_applyLiveButton = nullptr;
    QPushButton* m_nextSessionButton = nullptr;
    QPushButton* m_revertButton = nullptr;
    QPushButton* m_defaultsButton = nullptr;
    QLabel* m_setNameLabel = nullptr;
    QLineEdit* m_setNameEdit = nullptr;
    QPushButton* m_saveSetButton = nullptr;
    QLabel* m_loadLabel = nullptr;
    QComboBox* m_loadCombo = nullptr;
    QPushButton* m_loadButton = nullptr;
    QLabel* m_status = nullptr;
    QLabel* m_margins = nullptr;
};

}  // namespace softcpm
