#include "ui/PatientsPage.h"

#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/AppContext.h"
#include "ui/TherapyPlanDialog.h"
#include "ui/records/RecordStore.h"

namespace softcpm {

namespace {

enum PatientColumn { kRecordNumberColumn, kNameColumn, kBornColumn, kJointColumn, kPatientColumns };
enum PrescriptionColumn {
    kValidFromColumn,
    kLowerColumn,
    kUpperColumn,
    kSpeedColumn,
    kMinutesColumn,
    kPlanColumn,
    kNotesColumn,
    kPrescriptionColumns
};

const QStringList kSides = {QStringLiteral("left"), QStringLiteral("right")};

QTableWidget* makeTable(int columns, QWidget* parent) {
    auto* table = new QTableWidget(0, columns, parent);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->setVisible(false);
    table->horizontalHeader()->setStretchLastSection(true);
    table->setAlternatingRowColors(true);
    table->setTabKeyNavigation(false);  // Tab leaves the table, arrows move in it
    return table;
}

QLabel* makeErrorLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->hide();
    return label;
}

QDoubleSpinBox* makeSpin(double min, double max, double step, int decimals, QWidget* parent) {
    auto* spin = new QDoubleSpinBox(parent);
    spin->setRange(min, max);
    spin->setSingleStep(step);
    spin->setDecimals(decimals);
    return spin;
}

}  // namespace

const QStringList& PatientsPage::jointIds() {
    static const QStringList ids = {QStringLiteral("knee"),     QStringLiteral("elbow"),
                                    QStringLiteral("ankle"),    QStringLiteral("wrist"),
                                    QStringLiteral("shoulder"), QStringLiteral("hip")};
    return ids;
}

PatientsPage::PatientsPage(AppContext& context, QWidget* parent)
    : QWidget(parent), m_context(context) {
    buildUi();
    retranslateUi();
    connect(&m_context, &AppContext::userChanged, this, &PatientsPage::updateEnabled);
    connect(&m_context, &AppContext::patientChanged, this, [this] {
        if (m_context.patientId() != m_editedId && m_context.patientId() != 0) {
            selectPatient(m_context.patientId());
        }
    });
    reload();
    updateEnabled();
}

void PatientsPage::buildUi() {
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    auto* outer = new QHBoxLayout(this);
    outer->addWidget(splitter);

    // Left: search and list.
    auto* left = new QWidget(splitter);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    auto* searchRow = new QHBoxLayout;
    m_searchLabel = new QLabel(left);
    m_search = new QLineEdit(left);
    m_search->setObjectName(QStringLiteral("patientSearch"));
    m_search->setClearButtonEnabled(true);
    m_searchLabel->setBuddy(m_search);
    searchRow->addWidget(m_searchLabel);
    searchRow->addWidget(m_search, 1);
    leftLayout->addLayout(searchRow);
    m_list = makeTable(kPatientColumns, left);
    m_list->setObjectName(QStringLiteral("patientList"));
    leftLayout->addWidget(m_list, 1);
    m_newButton = new QPushButton(left);
    m_newButton->setObjectName(QStringLiteral("newPatient"));
    leftLayout->addWidget(m_newButton, 0, Qt::AlignLeft);

    // Right: the patient form, then the prescriptions; they scroll on a short screen (768 lines)
    // rather than push the window off it.
    auto* rightScroll = new QScrollArea(splitter);
    rightScroll->setObjectName(QStringLiteral("patientFormScroll"));
    rightScroll->setWidgetResizable(true);
    rightScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    rightScroll->setFrameShape(QFrame::NoFrame);
    auto* right = new QWidget();
    rightScroll->setWidget(right);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);

    m_patientBox = new QGroupBox(right);
    auto* patientForm = new QFormLayout(m_patientBox);
    m_recordNumberLabel = new QLabel(m_patientBox);
    m_recordNumber = new QLineEdit(m_patientBox);
    m_recordNumber->setObjectName(QStringLiteral("recordNumber"));
    m_recordNumber->setMaxLength(64);
    m_nameLabel = new QLabel(m_patientBox);
    m_name = new QLineEdit(m_patientBox);
    m_name->setObjectName(QStringLiteral("patientName"));
    m_name->setMaxLength(200);
    m_bornLabel = new QLabel(m_patientBox);
    m_born = new QDateEdit(m_patientBox);
    m_born->setObjectName(QStringLiteral("dateOfBirth"));
    m_born->setCalendarPopup(true);
    m_born->setMinimumDate(QDate(1900, 1, 1));
    m_born->setDate(QDate(1970, 1, 1));
    m_jointLabel = new QLabel(m_patientBox);
    m_joint = new QComboBox(m_patientBox);
    m_joint->setObjectName(QStringLiteral("joint"));
    for (const QString& joint : jointIds()) m_joint->addItem(joint, joint);
    m_sideLabel = new QLabel(m_patientBox);
    m_side = new QComboBox(m_patientBox);
    m_side->setObjectName(QStringLiteral("side"));
    for (const QString& side : kSides) m_side->addItem(side, side);
    m_notesLabel = new QLabel(m_patientBox);
    m_notes = new QPlainTextEdit(m_patientBox);
    m_notes->setObjectName(QStringLiteral("patientNotes"));
    m_notes->setTabChangesFocus(true);
    m_notes->setMaximumHeight(80);
    m_patientError = makeErrorLabel(m_patientBox);
    m_patientError->setObjectName(QStringLiteral("patientError"));
    m_saveButton = new QPushButton(m_patientBox);
    m_saveButton->setObjectName(QStringLiteral("savePatient"));
    m_saveButton->setDefault(true);
    const std::pair<QLabel*, QWidget*> patientRows[] = {{m_recordNumberLabel, m_recordNumber},
                                                        {m_nameLabel, m_name},
                                                        {m_bornLabel, m_born},
                                                        {m_jointLabel, m_joint},
                                                        {m_sideLabel, m_side},
                                                        {m_notesLabel, m_notes}};
    for (const auto& [label, field] : patientRows) {
        label->setBuddy(field);
        patientForm->addRow(label, field);
    }
    patientForm->addRow(m_patientError);
    patientForm->addRow(QString(), m_saveButton);
    rightLayout->addWidget(m_patientBox);

    m_prescriptionBox = new QGroupBox(right);
    auto* prescriptionLayout = new QVBoxLayout(m_prescriptionBox);
    m_prescriptions = makeTable(kPrescriptionColumns, m_prescriptionBox);
    m_prescriptions->setObjectName(QStringLiteral("prescriptionList"));
    prescriptionLayout->addWidget(m_prescriptions, 1);
    auto* prescriptionForm = new QFormLayout;
    m_lowerLabel = new QLabel(m_prescriptionBox);
    m_lower = makeSpin(-40.0, 40.0, 1.0, 1, m_prescriptionBox);
    m_lower->setObjectName(QStringLiteral("prescriptionLower"));
    m_lower->setValue(-30.0);
    m_upperLabel = new QLabel(m_prescriptionBox);
    m_upper = makeSpin(-40.0, 40.0, 1.0, 1, m_prescriptionBox);
    m_upper->setObjectName(QStringLiteral("prescriptionUpper"));
    m_upper->setValue(30.0);
    m_speedLabel = new QLabel(m_prescriptionBox);
    m_speed = makeSpin(0.5, 60.0, 0.5, 1, m_prescriptionBox);
    m_speed->setObjectName(QStringLiteral("prescriptionSpeed"));
    m_speed->setValue(10.0);
    m_minutesLabel = new QLabel(m_prescriptionBox);
    m_minutes = makeSpin(1.0, 600.0, 5.0, 0, m_prescriptionBox);
    m_minutes->setObjectName(QStringLiteral("prescriptionMinutes"));
    m_minutes->setValue(30.0);
    m_validFromLabel = new QLabel(m_prescriptionBox);
    m_validFrom = new QDateEdit(QDate::currentDate(), m_prescriptionBox);
    m_validFrom->setObjectName(QStringLiteral("prescriptionValidFrom"));
    m_validFrom->setCalendarPopup(true);
    m_prescriptionNotesLabel = new QLabel(m_prescriptionBox);
    m_prescriptionNotes = new QLineEdit(m_prescriptionBox);
    m_prescriptionNotes->setObjectName(QStringLiteral("prescriptionNotes"));
    m_prescriptionError = makeErrorLabel(m_prescriptionBox);
    m_prescriptionError->setObjectName(QStringLiteral("prescriptionError"));
    m_addPrescriptionButton = new QPushButton(m_prescriptionBox);
    m_addPrescriptionButton->setObjectName(QStringLiteral("addPrescription"));
    const std::pair<QLabel*, QWidget*> prescriptionRows[] = {
        {m_lowerLabel, m_lower},         {m_upperLabel, m_upper},
        {m_speedLabel, m_speed},         {m_minutesLabel, m_minutes},
        {m_validFromLabel, m_validFrom}, {m_prescriptionNotesLabel, m_prescriptionNotes}};
    for (const auto& [label, field] : prescriptionRows) {
        label->setBuddy(field);
        prescriptionForm->addRow(label, field);
    }
    m_planButton = new QPushButton(m_prescriptionBox);
    m_planButton->setObjectName(QStringLiteral("editPlan"));
    prescriptionForm->addRow(m_prescriptionError);
    auto* prescriptionButtons = new QHBoxLayout;
    prescriptionButtons->addWidget(m_addPrescriptionButton);
    prescriptionButtons->addWidget(m_planButton);
    prescriptionButtons->addStretch(1);
    prescriptionForm->addRow(QString(), prescriptionButtons);
    prescriptionLayout->addLayout(prescriptionForm);
    rightLayout->addWidget(m_prescriptionBox, 1);

    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 1);

    setTabOrder(m_search, m_list);
    setTabOrder(m_list, m_newButton);
    setTabOrder(m_newButton, m_recordNumber);
    setTabOrder(m_recordNumber, m_name);
    setTabOrder(m_name, m_born);
    setTabOrder(m_born, m_joint);
    setTabOrder(m_joint, m_side);
    setTabOrder(m_side, m_notes);
    setTabOrder(m_notes, m_saveButton);
    setTabOrder(m_saveButton, m_prescriptions);
    setTabOrder(m_prescriptions, m_lower);
    setTabOrder(m_lower, m_upper);
    setTabOrder(m_upper, m_speed);
    setTabOrder(m_speed, m_minutes);
    setTabOrder(m_minutes, m_validFrom);
    setTabOrder(m_validFrom, m_prescriptionNotes);
    setTabOrder(m_prescriptionNotes, m_addPrescriptionButton);
    setTabOrder(m_addPrescriptionButton, m_planButton);

    connect(m_search, &QLineEdit::textChanged, this, &PatientsPage::reload);
    connect(m_list, &QTableWidget::itemSelectionChanged, this, &PatientsPage::onSelectionChanged);
    connect(m_newButton, &QPushButton::clicked, this, &PatientsPage::newPatient);
    connect(m_saveButton, &QPushButton::clicked, this, &PatientsPage::savePatient);
    connect(m_addPrescriptionButton, &QPushButton::clicked, this, &PatientsPage::addPrescription);
    connect(m_planButton, &QPushButton::clicked, this, &PatientsPage::editPlan);
}

void PatientsPage::retranslateUi() {
    m_searchLabel->setText(tr("&Search:"));
    m_search->setPlaceholderText(tr("Record number or name"));
    m_search->setAccessibleName(tr("Search patients"));
    m_list->setHorizontalHeaderLabels(
        {tr("Record no."), tr("Name"), tr("Born"), tr("Joint / side")});
    m_list->setAccessibleName(tr("Patients"));
    m_newButton->setText(tr("&New patient"));
    m_newButton->setAccessibleName(tr("New patient"));

    m_patientBox->setTitle(tr("Patient"));
    m_recordNumberLabel->setText(tr("&Record number:"));
    m_recordNumber->setAccessibleName(tr("Record number"));
    m_recordNumber->setToolTip(tr("Unique, 1 to 64 characters"));
    m_nameLabel->setText(tr("Na&me:"));
    m_name->setAccessibleName(tr("Name"));
    m_bornLabel->setText(tr("&Date of birth:"));
    m_born->setAccessibleName(tr("Date of birth"));
    m_jointLabel->setText(tr("&Joint:"));
    m_joint->setAccessibleName(tr("Treated joint"));
    for (int i = 0; i < m_joint->count(); ++i) {
        m_joint->setItemText(i, jointLabel(m_joint->itemData(i).toString()));
    }
    m_sideLabel->setText(tr("S&ide:"));
    m_side->setAccessibleName(tr("Side"));
    for (int i = 0; i < m_side->count(); ++i) {
        m_side->setItemText(i, sideLabel(m_side->itemData(i).toString()));
    }
    m_notesLabel->setText(tr("N&otes:"));
    m_notes->setAccessibleName(tr("Patient notes"));
    m_patientError->setAccessibleName(tr("Patient form problem"));
    m_saveButton->setText(m_editedId == 0 ? tr("&Add patient") : tr("S&ave changes"));
    m_saveButton->setAccessibleName(m_saveButton->text().remove(QLatin1Char('&')));

    m_prescriptionBox->setTitle(tr("Prescriptions (newest first)"));
    m_prescriptions->setHorizontalHeaderLabels({tr("Valid from"), tr("Lower (°)"), tr("Upper (°)"),
                                                tr("Max speed (°/s)"), tr("Minutes"),
                                                tr("Therapy plan"), tr("Notes")});
    m_prescriptions->setAccessibleName(tr("Prescriptions"));
    m_lowerLabel->setText(tr("&Lower angle:"));
    m_lower->setSuffix(tr(" °"));
    m_lower->setAccessibleName(tr("Prescribed lower angle"));
    m_lower->setToolTip(tr("-40 to 40 °"));
    m_upperLabel->setText(tr("&Upper angle:"));
    m_upper->setSuffix(tr(" °"));
    m_upper->setAccessibleName(tr("Prescribed upper angle"));
    m_upper->setToolTip(tr("-40 to 40 °, at least 5 ° above the lower angle"));
    m_speedLabel->setText(tr("Max s&peed:"));
    m_speed->setSuffix(tr(" °/s"));
    m_speed->setAccessibleName(tr("Prescribed maximum speed"));
    m_speed->setToolTip(tr("0.5 to 60 °/s"));
    m_minutesLabel->setText(tr("Session &time:"));
    m_minutes->setSuffix(tr(" min"));
    m_minutes->setAccessibleName(tr("Prescribed session time"));
    m_minutes->setToolTip(tr("1 to 600 minutes per session"));
    m_validFromLabel->setText(tr("&Valid from:"));
    m_validFrom->setAccessibleName(tr("Prescription valid from"));
    m_prescriptionNotesLabel->setText(tr("Not&es:"));
    m_prescriptionNotes->setAccessibleName(tr("Prescription notes"));
    m_prescriptionError->setAccessibleName(tr("Prescription form problem"));
    m_addPrescriptionButton->setText(tr("New &prescription"));
    m_addPrescriptionButton->setAccessibleName(tr("New prescription"));
    m_planButton->setText(tr("T&herapy plan…"));
    m_planButton->setAccessibleName(tr("Therapy plan of the chosen prescription"));
    m_planButton->setToolTip(
        tr("How range and speed progress from session to session towards a goal, inside the "
           "chosen prescription (the newest when none is chosen)."));
}

void PatientsPage::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        reload();  // joint and side labels of the rows
        reloadPrescriptions();
    }
}

QString PatientsPage::jointLabel(const QString& joint) const {
    if (joint == QLatin1String("knee")) return tr("Knee");
    if (joint == QLatin1String("elbow")) return tr("Elbow");
    if (joint == QLatin1String("ankle")) return tr("Ankle");
    if (joint == QLatin1String("wrist")) return tr("Wrist");
    if (joint == QLatin1String("shoulder")) return tr("Shoulder");
    if (joint == QLatin1String("hip")) return tr("Hip");
    return joint;
}

QString PatientsPage::sideLabel(const QString& side) const {
    if (side == QLatin1String("left")) return tr("Left");
    if (side == QLatin1String("right")) return tr("Right");
    return side;
}

int PatientsPage::patientCount() const { return m_list->rowCount(); }

QString PatientsPage::patientError() const {
    return m_patientError->isHidden() ? QString() : m_patientError->text();
}

QString PatientsPage::prescriptionError() const {
    return m_prescriptionError->isHidden() ? QString() : m_prescriptionError->text();
}

void PatientsPage::showError(QLabel* label, const QString& message) {
    label->setText(message);
    label->setVisible(!message.isEmpty());
}

void PatientsPage::updateEnabled() {
    const bool canEdit = m_context.records() != nullptr && m_context.can(Role::Therapist);
    m_newButton->setEnabled(canEdit);
    m_saveButton->setEnabled(canEdit);
    m_addPrescriptionButton->setEnabled(canEdit && m_editedId != 0);
    m_planButton->setEnabled(canEdit && m_editedId != 0 && m_prescriptions->rowCount() > 0);
    for (QWidget* field :
         {static_cast<QWidget*>(m_lower), static_cast<QWidget*>(m_upper),
          static_cast<QWidget*>(m_speed), static_cast<QWidget*>(m_minutes),
          static_cast<QWidget*>(m_validFrom), static_cast<QWidget*>(m_prescriptionNotes)}) {
        field->setEnabled(canEdit && m_editedId != 0);
    }
}

void PatientsPage::reload() {
    RecordStore* store = m_context.records();
    m_patients.clear();
    if (store) {
        try {
            m_patients = store->patients(m_search->text().trimmed());
        } catch (const RecordsError& error) {
            showError(m_patientError, error.message());
        }
    }
    const QLocale locale;
    m_reloading = true;
    {
        const QSignalBlocker blocker(m_list);
        m_list->clearContents();
        m_list->setRowCount(static_cast<int>(m_patients.size()));
        int selectedRow = -1;
        for (int row = 0; row < static_cast<int>(m_patients.size()); ++row) {
            const Patient& patient = m_patients[static_cast<std::size_t>(row)];
            auto* number = new QTableWidgetItem(patient.recordNumber);
            number->setData(Qt::UserRole, patient.id);
            m_list->setItem(row, kRecordNumberColumn, number);
            m_list->setItem(row, kNameColumn, new QTableWidgetItem(patient.name));
            m_list->setItem(
                row, kBornColumn,
                new QTableWidgetItem(locale.toString(patient.dateOfBirth, QLocale::ShortFormat)));
            m_list->setItem(row, kJointColumn,
                            new QTableWidgetItem(tr("%1, %2").arg(jointLabel(patient.joint),
                                                                  sideLabel(patient.side))));
            if (patient.id == m_editedId) selectedRow = row;
        }
        if (selectedRow >= 0) m_list->selectRow(selectedRow);
    }
    m_list->resizeColumnsToContents();
    m_list->horizontalHeader()->setStretchLastSection(true);
    m_reloading = false;
}

bool PatientsPage::selectPatient(qint64 patientId) {
    for (int row = 0; row < m_list->rowCount(); ++row) {
        if (m_list->item(row, kRecordNumberColumn)->data(Qt::UserRole).toLongLong() == patientId) {
            m_list->selectRow(row);
            onSelectionChanged();
            return true;
        }
    }
    // Not listed under the current search: clear the search and try once more.
    if (!m_search->text().isEmpty()) {
        m_search->clear();
        return selectPatient(patientId);
    }
    return false;
}

void PatientsPage::onSelectionChanged() {
    if (m_reloading) return;
    const QList<QTableWidgetItem*> selected = m_list->selectedItems();
    if (selected.isEmpty()) return;
    const int row = selected.first()->row();
    const qint64 id = m_list->item(row, kRecordNumberColumn)->data(Qt::UserRole).toLongLong();
    for (const Patient& patient : m_patients) {
        if (patient.id == id) {
            showPatient(patient);
            break;
        }
    }
    m_context.setPatientId(id);
}

void PatientsPage::showPatient(const Patient& patient) {
    m_editedId = patient.id;
    m_recordNumber->setText(patient.recordNumber);
    m_name->setText(patient.name);
    m_born->setDate(patient.dateOfBirth.isValid() ? patient.dateOfBirth : QDate(1970, 1, 1));
    const int joint = m_joint->findData(patient.joint);
    m_joint->setCurrentIndex(joint >= 0 ? joint : 0);
    const int side = m_side->findData(patient.side);
    m_side->setCurrentIndex(side >= 0 ? side : 0);
    m_notes->setPlainText(patient.notes);
    showError(m_patientError, QString());
    showError(m_prescriptionError, QString());
    retranslateUi();  // the save button says "Save changes" now
    reloadPrescriptions();
    updateEnabled();
}

void PatientsPage::newPatient() {
    m_editedId = 0;
    {
        const QSignalBlocker blocker(m_list);
        m_list->clearSelection();
    }
    m_recordNumber->clear();
    m_name->clear();
    m_born->setDate(QDate(1970, 1, 1));
    m_joint->setCurrentIndex(0);
    m_side->setCurrentIndex(0);
    m_notes->clear();
    showError(m_patientError, QString());
    showError(m_prescriptionError, QString());
    retranslateUi();
    reloadPrescriptions();
    updateEnabled();
    m_recordNumber->setFocus();
}

bool PatientsPage::savePatient() {
    RecordStore* store = m_context.records();
    if (!store) {
        showError(m_patientError, tr("No records database is open."));
        return false;
    }
    if (!m_context.user()) {
        showError(m_patientError, tr("Log in to change patient records."));
        return false;
    }
    Patient patient;
    patient.id = m_editedId;
    patient.recordNumber = m_recordNumber->text().trimmed();
    patient.name = m_name->text().trimmed();
    patient.dateOfBirth = m_born->date();
    patient.joint = m_joint->currentData().toString();
    patient.side = m_side->currentData().toString();
    patient.notes = m_notes->toPlainText();
    qint64 id = m_editedId;
    try {
        if (id == 0) {
            id = store->addPatient(*m_context.user(), patient);
        } else {
            store->updatePatient(*m_context.user(), patient);
        }
    } catch (const RecordsError& error) {
        showError(m_patientError, error.message());
        return false;
    }
    showError(m_patientError, QString());
    m_editedId = id;
    reload();
    selectPatient(id);
    return true;
}

bool PatientsPage::addPrescription() {
    RecordStore* store = m_context.records();
    if (!store || m_editedId == 0) {
        showError(m_prescriptionError, tr("Choose or save a patient first."));
        return false;
    }
    if (!m_context.user()) {
        showError(m_prescriptionError, tr("Log in to change patient records."));
        return false;
    }
    Prescription prescription;
    prescription.patientId = m_editedId;
    prescription.lowerDeg = m_lower->value();
    prescription.upperDeg = m_upper->value();
    prescription.maxSpeedDegPerS = m_speed->value();
    prescription.sessionMinutes = m_minutes->value();
    prescription.validFrom = m_validFrom->date();
    prescription.notes = m_prescriptionNotes->text().trimmed();
    try {
        store->addPrescription(*m_context.user(), prescription);
    } catch (const RecordsError& error) {
        showError(m_prescriptionError, error.message());
        return false;
    }
    showError(m_prescriptionError, QString());
    m_prescriptionNotes->clear();
    reloadPrescriptions();
    // The session setup page reads the current prescription when the patient changes.
    emit m_context.patientChanged();
    return true;
}

bool PatientsPage::editPlan() {
    RecordStore* store = m_context.records();
    if (!store || m_editedId == 0 || !m_context.user() || m_prescriptions->rowCount() == 0) {
        return false;
    }
    const QList<QTableWidgetItem*> selected = m_prescriptions->selectedItems();
    const int row = selected.isEmpty() ? 0 : selected.first()->row();  // newest first
    const qint64 id = m_prescriptions->item(row, kValidFromColumn)->data(Qt::UserRole).toLongLong();
    std::optional<Prescription> prescription;
    try {
        prescription = store->prescription(id);
    } catch (const RecordsError& error) {
        showError(m_prescriptionError, error.message());
        return false;
    }
    if (!prescription) {
        return false;
    }
    auto* dialog = new TherapyPlanDialog(*store, *m_context.user(), *prescription, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this] {
        reloadPrescriptions();
        // The session setup page reads the plan's proposal when the patient changes.
        emit m_context.patientChanged();
    });
    dialog->open();
    return true;
}

void PatientsPage::reloadPrescriptions() {
    std::vector<Prescription> list;
    if (m_context.records() && m_editedId != 0) {
        try {
            list = m_context.records()->prescriptions(m_editedId);
        } catch (const RecordsError& error) {
            showError(m_prescriptionError, error.message());
        }
    }
    const QLocale locale;
    m_prescriptions->clearContents();
    m_prescriptions->setRowCount(static_cast<int>(list.size()));
    for (int row = 0; row < static_cast<int>(list.size()); ++row) {
        const Prescription& p = list[static_cast<std::size_t>(row)];
        const auto number = [&](double value, int decimals) {
            auto* item = new QTableWidgetItem(locale.toString(value, 'f', decimals));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            return item;
        };
        auto* validFrom = new QTableWidgetItem(locale.toString(p.validFrom, QLocale::ShortFormat));
        validFrom->setData(Qt::UserRole, p.id);
        m_prescriptions->setItem(row, kValidFromColumn, validFrom);
        m_prescriptions->setItem(row, kLowerColumn, number(p.lowerDeg, 1));
        m_prescriptions->setItem(row, kUpperColumn, number(p.upperDeg, 1));
        m_prescriptions->setItem(row, kSpeedColumn, number(p.maxSpeedDegPerS, 1));
        m_prescriptions->setItem(row, kMinutesColumn, number(p.sessionMinutes, 0));
        std::optional<TherapyPlan> plan;
        try {
            plan = m_context.records()->therapyPlan(p.id);
        } catch (const RecordsError&) {
            // shown as no plan; the dialog names the error when opened
        }
        m_prescriptions->setItem(
            row, kPlanColumn,
            new QTableWidgetItem(plan ? tr("%1 to %2 ° → %3 to %4 °, %5 → %6 °/s")
                                            .arg(locale.toString(plan->startLowerDeg, 'f', 0),
                                                 locale.toString(plan->startUpperDeg, 'f', 0),
                                                 locale.toString(plan->goalLowerDeg, 'f', 0),
                                                 locale.toString(plan->goalUpperDeg, 'f', 0),
                                                 locale.toString(plan->startSpeedDegPerS, 'f', 1),
                                                 locale.toString(plan->goalSpeedDegPerS, 'f', 1))
                                      : QStringLiteral("–")));
        m_prescriptions->setItem(row, kNotesColumn, new QTableWidgetItem(p.notes));
    }
    m_prescriptions->resizeColumnsToContents();
    m_prescriptions->horizontalHeader()->setStretchLastSection(true);
    updateEnabled();
}

}  // namespace softcpm
