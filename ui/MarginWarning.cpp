#include "ui/MarginWarning.h"

#include <QCoreApplication>
#include <QMessageBox>
#include <QPushButton>

#include "ui/AppContext.h"
#include "ui/GainMargins.h"

namespace softcpm {

bool confirmPredictedMargins(QWidget* parent, AppContext& context, const QString& kind,
                             const std::vector<ParameterSpec>& specs,
                             const std::map<QString, double>& values, qint64 sessionId,
                             QString* note) {
    const std::optional<IdentifiedModel>& model = context.identifiedModel();
    if (!model) {
        if (note != nullptr) {
            *note = QCoreApplication::translate(
                "softcpm::MarginWarning",
                "No identified model: the margins of these gains are not known.");
        }
        return true;
    }
    const std::optional<LoopMargins> margins = predictedMargins(*model, kind, specs, values);
    if (!margins) {
        if (note != nullptr) {
            *note = QCoreApplication::translate(
                "softcpm::MarginWarning", "The margins of this controller cannot be predicted.");
        }
        return true;
    }
    const QString predicted =
        QCoreApplication::translate("softcpm::MarginWarning",
                                    "Predicted phase margin %1 deg, gain margin %2 dB at %3 Hz.")
            .arg(margins->phaseMarginDeg, 0, 'f', 1)
            .arg(margins->gainMarginDb, 0, 'f', 1)
            .arg(margins->crossoverHz, 0, 'f', 2);
    if (note != nullptr) {
        *note = predicted;
    }
    if (margins->phaseMarginDeg >= kMinManualPhaseMarginDeg) {
        return true;
    }
    QMessageBox box(QMessageBox::Warning,
                    QCoreApplication::translate("softcpm::MarginWarning", "Low phase margin"),
                    QCoreApplication::translate(
                        "softcpm::MarginWarning",
                        "With these %1 gains the identified machine's loop model predicts a phase "
                        "margin of %2 deg, below %3 deg: the joint may ring or oscillate.\n\n%4\n\n"
                        "Apply them anyway? Your confirmation is recorded in the audit log.")
                        .arg(kind)
                        .arg(margins->phaseMarginDeg, 0, 'f', 1)
                        .arg(kMinManualPhaseMarginDeg, 0, 'f', 0)
                        .arg(predicted),
                    QMessageBox::NoButton, parent);
    box.setObjectName(QStringLiteral("lowMarginWarning"));
    QPushButton* apply =
        box.addButton(QCoreApplication::translate("softcpm::MarginWarning", "Apply anyway"),
                      QMessageBox::AcceptRole);
    apply->setObjectName(QStringLiteral("applyAnyway"));
    QPushButton* cancel = box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(cancel);
    box.setEscapeButton(cancel);
    box.exec();
    if (box.clickedButton() != apply) {
        if (note != nullptr) {
            *note = QCoreApplication::translate(
                        "softcpm::MarginWarning",
                        "Not applied: the predicted phase margin is %1 deg, below %2 deg.")
                        .arg(margins->phaseMarginDeg, 0, 'f', 1)
                        .arg(kMinManualPhaseMarginDeg, 0, 'f', 0);
        }
        return false;
    }
    if (RecordStore* store = context.records(); store != nullptr && context.user()) {
        try {
            store->recordCommissioning(*context.user(), QStringLiteral("gains"), sessionId,
                                       kind + QStringLiteral(" phase margin warning confirmed"),
                                       QString(),
                                       QStringLiteral("PM %1 deg, GM %2 dB at %3 Hz")
                                           .arg(margins->phaseMarginDeg, 0, 'f', 1)
                                           .arg(margins->gainMarginDb, 0, 'f', 1)
                                           .arg(margins->crossoverHz, 0, 'f', 2));
        } catch (const RecordsError& e) {
            if (note != nullptr) {
                *note = QCoreApplication::translate(
                            "softcpm::MarginWarning",
                            "Not applied: the confirmation could not be written to the audit "
                            "log: %1")
                            .arg(e.message());
            }
            return false;
        }
    }
    if (note != nullptr) {
        *note = QCoreApplication::translate("softcpm::MarginWarning",
                                            "Applied against the warning (recorded): %1")
                    .arg(predicted);
    }
    return true;
}

}  // namespace softcpm
