#include "ui/TherapyPlanDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/records/RecordStore.h"

namespace softcpm {

namespace {

/// Wider than allowed on purpose: a value outside the prescription is refused with its reason
/// instead of being clamped silently.
QDoubleSpinBox* makeSpin(const QString& name, double min, double max, double step,
                         const QString& suffix, QWidget* parent) {
    auto* spin = new QDoubleSpinBox(parent);
    spin->setObjectName(name);
    spin->setRange(min, max);
    spin->setSingleStep(step);
    spin->setDecimals(1);
    spin->setSuffix(suffix);
    return spin;
}

}  // namespace

TherapyPlanDialog::TherapyPlanDialog(RecordStore& store, const User& user,
                                     const Prescription& prescription, QWidget* parent)
    : QDialog(parent), m_store(store), m_user(user), m_prescription(prescription) {
    setObjectName(QStringLiteral("therapyPlanDialog"));
    setWindowTitle(tr("Therapy plan"));
    setMinimumWidth(fontMetrics().averageCharWidth() * 64);  // the explanation in a few lines
    auto* layout = new QVBoxLayout(this);
    const QLocale locale;
    m_prescriptionText = new QLabel(this);
    m_prescriptionText->setWordWrap(true);
    m_prescriptionText->setText(
        tr("Prescription from %1: %2 to %3 °, at most %4 °/s. The plan proposes each "
           "session's range and speed from the last session's results, inside it.")
            .arg(locale.toString(prescription.validFrom, QLocale::ShortFormat),
                 locale.toString(prescription.lowerDeg, 'f', 1),
                 locale.toString(prescription.upperDeg, 'f', 1),
                 locale.toString(prescription.maxSpeedDegPerS, 'f', 1)));
    layout->addWidget(m_prescriptionText);

    auto* form = new QFormLayout;
    const QString deg = tr(" °");
    const QString degPerS = tr(" °/s");
    m_startLower = makeSpin(QStringLiteral("planStartLower"), -40, 40, 1, deg, this);
    m_startUpper = makeSpin(QStringLiteral("planStartUpper"), -40, 40, 1, deg, this);
    m_startSpeed = makeSpin(QStringLiteral("planStartSpeed"), 0.5, 60, 0.5, degPerS, this);
    m_goalLower = makeSpin(QStringLiteral("planGoalLower"), -40, 40, 1, deg, this);
    m_goalUpper = makeSpin(QStringLiteral("planGoalUpper"), -40, 40, 1, deg, this);
    m_goalSpeed = makeSpin(QStringLiteral("planGoalSpeed"), 0.5, 60, 0.5, degPerS, this);
    m_rangeStep = makeSpin(QStringLiteral("planRangeStep"), 0, 20, 0.5, deg, this);
    m_speedStep = makeSpin(QStringLiteral("planSpeedStep"), 0, 20, 0.5, degPerS, this);
    form->addRow(tr("Start &lower angle:"), m_startLower);
    form->addRow(tr("Start &upper angle:"), m_startUpper);
    form->addRow(tr("Start &speed:"), m_startSpeed);
    form->addRow(tr("&Goal lower angle:"), m_goalLower);
    form->addRow(tr("Goal upp&er angle:"), m_goalUpper);
    form->addRow(tr("Goal spee&d:"), m_goalSpeed);
    form->addRow(tr("&Range step (each end, per session):"), m_rangeStep);
    form->addRow(tr("Speed ste&p (per session):"), m_speedStep);
    layout->addLayout(form);
    m_holdReverse = new QCheckBox(tr("Hold after a re&verse on load"), this);
    m_holdReverse->setObjectName(QStringLiteral("planHoldReverse"));
    m_holdPatientStop = new QCheckBox(tr("Hold after a patient s&top"), this);
    m_holdPatientStop->setObjectName(QStringLiteral("planHoldPatientStop"));
    m_holdIncomplete = new QCheckBox(tr("Hold after a session that did &not complete"), this);
    m_holdIncomplete->setObjectName(QStringLiteral("planHoldIncomplete"));
    for (QCheckBox* box : {m_holdReverse, m_holdPatientStop, m_holdIncomplete}) {
        layout->addWidget(box);
    }
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("planError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->hide();
    layout->addWidget(m_error);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    layout->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &TherapyPlanDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &TherapyPlanDialog::reject);

    std::optional<TherapyPlan> existing;
    try {
        existing = m_store.therapyPlan(prescription.id);
    } catch (const RecordsError& e) {
        m_error->setText(e.message());
        m_error->show();
    }
    if (existing) {
        m_planId = existing->id;
        setPlan(*existing);
    } else {
        // A start in the middle half of the prescribed range, towards all of it.
        TherapyPlan plan;
        const double centre = (prescription.lowerDeg + prescription.upperDeg) / 2.0;
        const double quarter = (prescription.upperDeg - prescription.lowerDeg) / 4.0;
        plan.startLowerDeg = std::round(centre - quarter);
        plan.startUpperDeg = std::round(centre + quarter);
        plan.goalLowerDeg = prescription.lowerDeg;
        plan.goalUpperDeg = prescription.upperDeg;
        plan.goalSpeedDegPerS = prescription.maxSpeedDegPerS;
        plan.startSpeedDegPerS = std::min(5.0, prescription.maxSpeedDegPerS);
        plan.rangeStepDeg = 5.0;
        plan.speedStepDegPerS = 1.0;
        setPlan(plan);
    }
}

TherapyPlan TherapyPlanDialog::plan() const {
    TherapyPlan p;
    p.id = m_planId;
    p.prescriptionId = m_prescription.id;
    p.startLowerDeg = m_startLower->value();
    p.startUpperDeg = m_startUpper->value();
    p.startSpeedDegPerS = m_startSpeed->value();
    p.goalLowerDeg = m_goalLower->value();
    p.goalUpperDeg = m_goalUpper->value();
    p.goalSpeedDegPerS = m_goalSpeed->value();
    p.rangeStepDeg = m_rangeStep->value();
    p.speedStepDegPerS = m_speedStep->value();
    p.holdOnReverseOnLoad = m_holdReverse->isChecked();
    p.holdOnPatientStop = m_holdPatientStop->isChecked();
    p.holdOnIncomplete = m_holdIncomplete->isChecked();
    return p;
}

void TherapyPlanDialog::setPlan(const TherapyPlan& p) {
    m_startLower->setValue(p.startLowerDeg);
    m_startUpper->setValue(p.startUpperDeg);
    m_startSpeed->setValue(p.startSpeedDegPerS);
    m_goalLower->setValue(p.goalLowerDeg);
    m_goalUpper->setValue(p.goalUpperDeg);
    m_goalSpeed->setValue(p.goalSpeedDegPerS);
    m_rangeStep->setValue(p.rangeStepDeg);
    m_speedStep->setValue(p.speedStepDegPerS);
    m_holdReverse->setChecked(p.holdOnReverseOnLoad);
    m_holdPatientStop->setChecked(p.holdOnPatientStop);
    m_holdIncomplete->setChecked(p.holdOnIncomplete);
}

bool TherapyPlanDialog::save() {
    try {
        m_planId = m_store.setTherapyPlan(m_user, plan());
    } catch (const RecordsError& e) {
        m_error->setText(e.message());
        m_error->show();
        return false;
    }
    m_error->clear();
    m_error->hide();
    return true;
}

QString TherapyPlanDialog::error() const {
    return m_error->isHidden() ? QString() : m_error->text();
}

void TherapyPlanDialog::accept() {
    if (save()) {
        QDialog::accept();
    }
}

}  // namespace softcpm
