#include "ui/SessionsPage.h"

#include <QCheckBox>
#include <QDateEdit>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QTableWidget>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <memory>

#include "ui/AppContext.h"
#include "ui/ProgressView.h"
#include "ui/ReplayPlotWindow.h"
#include "ui/SessionReport.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SessionArchive.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionHdf5Export.h"

namespace softcpm {

namespace {

enum Column {
    kStartColumn,
    kPatientColumn,
    kDurationColumn,
    kUserColumn,
    kDeviceColumn,
    kControllerColumn,
    kStatusColumn,
    kRangeColumn,
    kRmsColumn,
    kColumnCount
};

constexpr int kRecentLimit = 200;

QString formatDuration(qint64 seconds) {
    if (seconds < 0) return {};
    return QStringLiteral("%1:%2:%3")
        .arg(seconds / 3600)
        .arg((seconds / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(seconds % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

SessionsPage::SessionsPage(AppContext& context, QWidget* parent)
    : QWidget(parent), m_context(context) {
    buildUi();
    retranslateUi();
    connect(&m_context, &AppContext::patientChanged, this, &SessionsPage::reload);
    connect(&m_context, &AppContext::userChanged, this, &SessionsPage::updateEnabled);
    reload();
}

SessionsPage::~SessionsPage() {
    // The worker does database and file work only (never waits for this thread): joining
    // cannot deadlock. Its queued continuation dies with this object.
    if (m_worker.joinable()) m_worker.join();
}

void SessionsPage::buildUi() {
    auto* outer = new QVBoxLayout(this);
    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("sessionsTabs"));
    outer->addWidget(m_tabs);

    m_listTab = new QWidget(m_tabs);
    auto* layout = new QVBoxLayout(m_listTab);
    auto* top = new QHBoxLayout;
    m_title = new QLabel(m_listTab);
    m_title->setObjectName(QStringLiteral("sessionsTitle"));
    QFont bold = m_title->font();
    bold.setBold(true);
    m_title->setFont(bold);
    top->addWidget(m_title, 1);
    m_allSessions = new QCheckBox(m_listTab);
    m_allSessions->setObjectName(QStringLiteral("allSessions"));
    top->addWidget(m_allSessions);
    layout->addLayout(top);

    m_table = new QTableWidget(0, kColumnCount, m_listTab);
    m_table->setObjectName(QStringLiteral("sessionList"));
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setTabKeyNavigation(false);
    layout->addWidget(m_table, 1);

    auto* buttons = new QHBoxLayout;
    m_exportButton = new QPushButton(m_listTab);
    m_exportButton->setObjectName(QStringLiteral("exportSession"));
    m_reportButton = new QPushButton(m_listTab);
    m_reportButton->setObjectName(QStringLiteral("sessionReport"));
    m_importButton = new QPushButton(m_listTab);
    m_importButton->setObjectName(QStringLiteral("importReplay"));
    buttons->addWidget(m_exportButton);
    buttons->addWidget(m_reportButton);
    m_archiveButton = new QPushButton(m_listTab);
    m_archiveButton->setObjectName(QStringLiteral("archiveSessions"));
    m_restoreButton = new QPushButton(m_listTab);
    m_restoreButton->setObjectName(QStringLiteral("restoreArchive"));
    buttons->addStretch(1);
    buttons->addWidget(m_archiveButton);
    buttons->addWidget(m_restoreButton);
    buttons->addWidget(m_importButton);
    layout->addLayout(buttons);

    auto* statusRow = new QHBoxLayout;
    m_busyBar = new QProgressBar(m_listTab);
    m_busyBar->setObjectName(QStringLiteral("sessionsBusy"));
    m_busyBar->setRange(0, 0);  // busy: the work does not report its progress
    m_busyBar->setMaximumWidth(160);
    m_busyBar->setTextVisible(false);
    m_busyBar->hide();
    m_statusLabel = new QLabel(m_listTab);
    m_statusLabel->setObjectName(QStringLiteral("sessionsStatus"));
    m_statusLabel->setWordWrap(true);
    m_statusLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    statusRow->addWidget(m_busyBar);
    statusRow->addWidget(m_statusLabel, 1);
    layout->addLayout(statusRow);

    m_tabs->addTab(m_listTab, QString());
    m_progress = new ProgressView(m_context, m_tabs);
    m_tabs->addTab(m_progress, QString());

    setTabOrder(m_allSessions, m_table);
    setTabOrder(m_table, m_exportButton);
    setTabOrder(m_exportButton, m_reportButton);
    setTabOrder(m_reportButton, m_archiveButton);
    setTabOrder(m_archiveButton, m_restoreButton);
    setTabOrder(m_restoreButton, m_importButton);

    connect(m_allSessions, &QCheckBox::toggled, this, &SessionsPage::reload);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, &SessionsPage::updateEnabled);
    connect(m_exportButton, &QPushButton::clicked, this, [this] { exportSelected(); });
    connect(m_reportButton, &QPushButton::clicked, this, [this] { writeReport(); });
    connect(m_importButton, &QPushButton::clicked, this, [this] { importForReplay(); });
    connect(m_archiveButton, &QPushButton::clicked, this, [this] { archiveSessionsBefore(); });
    connect(m_restoreButton, &QPushButton::clicked, this, [this] { restoreFromArchive(); });
}

void SessionsPage::retranslateUi() {
    m_tabs->setTabText(0, tr("&Sessions"));
    m_tabs->setTabText(1, tr("P&rogress"));
    m_allSessions->setText(tr("Show recent sessions of &all patients"));
    m_allSessions->setAccessibleName(tr("Show recent sessions of all patients"));
    m_table->setHorizontalHeaderLabels({tr("Start"), tr("Patient"), tr("Duration"), tr("User"),
                                        tr("Device"), tr("Controller"), tr("Status"),
                                        tr("Range reached"), tr("RMS error")});
    m_table->setAccessibleName(tr("Recorded sessions"));
    m_exportButton->setText(tr("&Export CSV/JSON…"));
    m_exportButton->setAccessibleName(tr("Export the session as CSV and JSON"));
    m_exportButton->setToolTip(tr("Writes samples.csv, events.csv and session.json"));
    m_reportButton->setText(tr("PDF re&port…"));
    m_reportButton->setAccessibleName(tr("Write the session's PDF report"));
    m_importButton->setText(tr("&Import CSV for replay…"));
    m_importButton->setAccessibleName(tr("Import a samples CSV for replay"));
    m_archiveButton->setText(tr("Ar&chive older…"));
    m_archiveButton->setAccessibleName(tr("Archive the samples of older sessions"));
    m_archiveButton->setToolTip(
        tr("Moves the samples of sessions started before a date into one "
           "archive file each; the sessions, metrics and events stay"));
    m_restoreButton->setText(tr("Res&tore…"));
    m_restoreButton->setAccessibleName(tr("Restore a session's samples from its archive file"));
    m_busyBar->setAccessibleName(tr("Working"));
    m_statusLabel->setAccessibleName(tr("Export status"));
}

void SessionsPage::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        reload();  // status and device texts of the rows
    }
}

void SessionsPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    reload();  // a session may have ended since
}

void SessionsPage::reload() {
    const qint64 selected = selectedSessionId();
    RecordStore* store = m_context.records();
    const qint64 patientId = m_context.patientId();
    const bool all = m_allSessions->isChecked() || patientId == 0;
    m_sessions.clear();
    std::map<qint64, QString> logins;
    std::map<qint64, QString> recordNumbers;
    QString patientName;
    if (store) {
        try {
            if (all) {
                m_sessions = store->recentSessions(kRecentLimit);
            } else {
                m_sessions = store->sessions(patientId);
                std::reverse(m_sessions.begin(), m_sessions.end());  // newest first
            }
            for (const User& user : store->users()) logins[user.id] = user.login;
            for (const SessionRecord& s : m_sessions) {
                if (s.patientId != 0 && !recordNumbers.count(s.patientId)) {
                    const auto patient = store->patient(s.patientId);
                    recordNumbers[s.patientId] = patient ? patient->recordNumber : QString();
                    if (patient && s.patientId == patientId) patientName = patient->name;
                }
            }
            if (!all && patientName.isEmpty()) {
                if (const auto patient = store->patient(patientId)) patientName = patient->name;
            }
        } catch (const RecordsError& error) {
            setStatus(error.message(), true);
        }
    }
    m_title->setText(all ? tr("Recent sessions (all patients)")
                         : tr("Sessions of %1").arg(patientName));
    m_table->setColumnHidden(kPatientColumn, !all);

    const QLocale locale;
    const QColor simulationColor(255, 236, 179);  // the amber of the simulation banner
    const QColor interruptedColor(255, 204, 128);
    const QColor abortedColor(255, 179, 179);
    const QSignalBlocker blocker(m_table);
    m_table->clearContents();
    m_table->setRowCount(static_cast<int>(m_sessions.size()));
    int selectedRow = -1;
    for (int row = 0; row < static_cast<int>(m_sessions.size()); ++row) {
        const SessionRecord& s = m_sessions[static_cast<std::size_t>(row)];
        auto* start =
            new QTableWidgetItem(locale.toString(s.startedAt.toLocalTime(), QLocale::ShortFormat));
        start->setData(Qt::UserRole, s.id);
        m_table->setItem(row, kStartColumn, start);
        m_table->setItem(
            row, kPatientColumn,
            new QTableWidgetItem(s.patientId == 0 ? tr("training") : recordNumbers[s.patientId]));
        // A simulation runs faster than the clock: its duration is the session's own time
        // (what the report and the metrics say), labelled, with the wall clock beside it.
        const qint64 wallS = s.endedAt.isValid() ? s.startedAt.secsTo(s.endedAt) : -1;
        const double sessionS = s.metrics.value(QStringLiteral("duration_s")).toDouble(-1.0);
        auto* duration = new QTableWidgetItem(wallS >= 0 ? formatDuration(wallS) : tr("running"));
        if (wallS >= 0 && s.simulation && sessionS >= 0.0) {
            duration->setText(tr("%1 (simulated)").arg(formatDuration(qRound64(sessionS))));
            duration->setToolTip(
                tr("Session time in the simulation; wall clock %1").arg(formatDuration(wallS)));
        }
        m_table->setItem(row, kDurationColumn, duration);
        const auto login = logins.find(s.userId);
        m_table->setItem(row, kUserColumn,
                         new QTableWidgetItem(login != logins.end() ? login->second
                                                                    : QString::number(s.userId)));
        auto* device = new QTableWidgetItem(s.simulation ? tr("SIM: %1").arg(s.device) : s.device);
        if (s.simulation) {
            device->setBackground(simulationColor);
            device->setToolTip(tr("Simulated joint: no patient was treated"));
        }
        m_table->setItem(row, kDeviceColumn, device);
        m_table->setItem(
            row, kControllerColumn,
            new QTableWidgetItem(s.gainSetName.isEmpty()
                                     ? s.controllerKind
                                     : tr("%1 (%2)").arg(s.controllerKind, s.gainSetName)));
        QString statusText;
        switch (s.status) {
            case SessionStatus::Running:
                statusText = tr("running");
                break;
            case SessionStatus::Completed:
                statusText = tr("completed");
                break;
            case SessionStatus::Stopped:
                statusText = tr("stopped");
                break;
            case SessionStatus::Aborted:
                statusText = tr("aborted");
                break;
            case SessionStatus::Interrupted:
                statusText = tr("interrupted");
                break;
        }
        std::optional<SessionArchiveEntry> archived;
        if (Database* db = m_context.database()) {
            try {
                archived = sessionArchiveEntry(*db, s.id);
            } catch (const RecordsError&) {
                // an older database without archives: nothing is archived
            }
        }
        if (archived) statusText = tr("%1, archived").arg(statusText);
        auto* status = new QTableWidgetItem(statusText);
        if (archived) {
            status->setToolTip(tr("The samples are in %1 (archived %2); Restore puts them back")
                                   .arg(QDir::toNativeSeparators(archived->file),
                                        locale.toString(archived->archivedAt.toLocalTime(),
                                                        QLocale::ShortFormat)));
        }
        if (s.status == SessionStatus::Interrupted) {
            status->setBackground(interruptedColor);
            status->setToolTip(tr("The program ended while this session was recorded"));
        } else if (s.status == SessionStatus::Aborted) {
            status->setBackground(abortedColor);
            status->setToolTip(tr("Ended in the safe state (fault or emergency stop)"));
        }
        m_table->setItem(row, kStatusColumn, status);
        const QJsonValue range = s.metrics.value(QLatin1String("range_reached_deg"));
        const QJsonValue low = s.metrics.value(QLatin1String("min_angle_deg"));
        const QJsonValue high = s.metrics.value(QLatin1String("max_angle_deg"));
        auto* rangeItem = new QTableWidgetItem(
            range.isDouble() ? tr("%1° (%2° to %3°)")
                                   .arg(locale.toString(range.toDouble(), 'f', 1),
                                        locale.toString(low.toDouble(), 'f', 1),
                                        locale.toString(high.toDouble(), 'f', 1))
                             : QStringLiteral("–"));
        m_table->setItem(row, kRangeColumn, rangeItem);
        const QJsonValue rms = s.metrics.value(QLatin1String("rms_error_deg"));
        auto* rmsItem = new QTableWidgetItem(
            rms.isDouble() ? tr("%1°").arg(locale.toString(rms.toDouble(), 'f', 2))
                           : QStringLiteral("–"));
        rmsItem->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_table->setItem(row, kRmsColumn, rmsItem);
        if (s.id == selected) selectedRow = row;
    }
    if (selectedRow >= 0) m_table->selectRow(selectedRow);
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setStretchLastSection(true);
    updateEnabled();
}

int SessionsPage::sessionCount() const { return m_table->rowCount(); }

bool SessionsPage::selectSession(qint64 sessionId) {
    for (int row = 0; row < m_table->rowCount(); ++row) {
        if (m_table->item(row, kStartColumn)->data(Qt::UserRole).toLongLong() == sessionId) {
            m_table->selectRow(row);
            updateEnabled();
            return true;
        }
    }
    return false;
}

qint64 SessionsPage::selectedSessionId() const {
    const QList<QTableWidgetItem*> items = m_table->selectedItems();
    if (items.isEmpty()) return 0;
    return m_table->item(items.first()->row(), kStartColumn)->data(Qt::UserRole).toLongLong();
}

QString SessionsPage::statusText() const { return m_status; }

int SessionsPage::progressPerMille() const {
    return m_busyBar->maximum() == 0 ? -1 : m_busyBar->value();
}

void SessionsPage::setStatus(const QString& text, bool error) {
    m_status = text;
    m_statusIsError = error;
    m_statusLabel->setText(text);
    m_statusLabel->setStyleSheet(error ? QStringLiteral("color: #b00020; font-weight: bold;")
                                       : QString());
}

void SessionsPage::updateEnabled() {
    const bool haveSession = selectedSessionId() != 0 && m_context.database() != nullptr;
    m_exportButton->setEnabled(haveSession && !m_busy);
    m_reportButton->setEnabled(haveSession && !m_busy);
    m_importButton->setEnabled(!m_busy);
    const bool admin = m_context.database() != nullptr && m_context.can(Role::Administrator);
    m_archiveButton->setVisible(admin);
    m_restoreButton->setVisible(admin);
    m_archiveButton->setEnabled(admin && !m_busy);
    m_restoreButton->setEnabled(admin && !m_busy);
}

void SessionsPage::reportProgress(qint64 done, qint64 total) {
    // From the worker: the bar is the GUI thread's.
    QMetaObject::invokeMethod(
        this,
        [this, done, total] {
            if (!m_busy || total <= 0) return;
            m_busyBar->setRange(0, 1000);
            m_busyBar->setValue(static_cast<int>(std::clamp<qint64>(done * 1000 / total, 0, 1000)));
            emit progressChanged(m_busyBar->value());
        },
        Qt::QueuedConnection);
}

bool SessionsPage::startJob(const QString& busyText, std::function<Continuation()> work) {
    if (m_busy) return false;
    if (m_worker.joinable()) m_worker.join();  // the previous one has finished
    m_busy = true;
    m_busyBar->show();
    setStatus(busyText, false);
    updateEnabled();
    QThread* guiThread = thread();
    m_worker = std::thread([this, guiThread, work = std::move(work)] {
        const bool offGuiThread = QThread::currentThread() != guiThread;
        Continuation done;
        try {
            done = work();
        } catch (const std::exception& error) {
            const QString message = QString::fromUtf8(error.what());
            done = [this, message] { finishJob(false, message); };
        }
        QMetaObject::invokeMethod(
            this,
            [this, offGuiThread, done = std::move(done)] {
                m_lastJobOffGuiThread = offGuiThread;
                if (m_worker.joinable()) m_worker.join();
                done();
            },
            Qt::QueuedConnection);
    });
    return true;
}

void SessionsPage::finishJob(bool ok, const QString& message) {
    m_busy = false;
    m_busyBar->hide();
    m_busyBar->setRange(0, 0);  // busy again for the next job, until it reports progress
    setStatus(message, !ok);
    updateEnabled();
    emit jobFinished(ok);
}

bool SessionsPage::exportSelected(const QString& dir) {
    const qint64 id = selectedSessionId();
    if (id == 0 || !m_context.database() || m_busy) return false;
    QString target = dir;
    if (target.isEmpty()) {
        target = QFileDialog::getExistingDirectory(this, tr("Export session %1 into").arg(id));
        if (target.isEmpty()) return false;
    }
    const DatabaseLocation location = m_context.database()->location();
    return startJob(tr("Exporting session %1…").arg(id), [this, location, id, target] {
        QStringList damaged;
        {
            const std::unique_ptr<Database> db =
                Database::open(location, Database::OpenMode::OpenExisting);
            // Two passes over the samples (CSV, then HDF5): the bar shows both in one.
            for (const DamagedSampleBlock& block : exportSessionFiles(
                     *db, id, target,
                     [this](qint64 done, qint64 total) { reportProgress(done, 2 * total); })) {
                damaged << block.describe();
            }
            // The engineers' file beside them: one dataset per channel with its unit (the
            // same blocks are missing from it as from samples.csv).
            exportSessionHdf5(
                *db, id, QDir(target).filePath(QStringLiteral("session.h5")),
                [this](qint64 done, qint64 total) { reportProgress(total + done, 2 * total); });
        }
        return Continuation([this, id, target, damaged] {
            if (!damaged.isEmpty()) {
                // Everything readable was exported; say which samples are missing and why.
                finishJob(false, tr("Session %1 exported to %2 without %n damaged sample "
                                    "block(s): %3",
                                    nullptr, static_cast<int>(damaged.size()))
                                     .arg(id)
                                     .arg(QDir::toNativeSeparators(target),
                                          damaged.join(QStringLiteral("; "))));
                return;
            }
            finishJob(true, tr("Session %1 exported to %2 (samples.csv, events.csv, "
                               "session.json, session.h5).")
                                .arg(id)
                                .arg(QDir::toNativeSeparators(target)));
        });
    });
}

bool SessionsPage::writeReport(const QString& path) {
    const qint64 id = selectedSessionId();
    if (id == 0 || !m_context.database() || m_busy) return false;
    QString target = path;
    if (target.isEmpty()) {
        target = QFileDialog::getSaveFileName(
            this, tr("PDF report of session %1").arg(id),
            QDir::home().filePath(QStringLiteral("session-%1.pdf").arg(id)),
            tr("PDF files (*.pdf)"));
        if (target.isEmpty()) return false;
    }
    const DatabaseLocation location = m_context.database()->location();
    // The database work runs on the worker; the Qwt plots (widgets) render on this thread.
    return startJob(tr("Writing the report of session %1…").arg(id), [this, location, id, target] {
        auto data = std::make_shared<SessionReportData>();
        {
            const std::unique_ptr<Database> db =
                Database::open(location, Database::OpenMode::OpenExisting);
            *data = loadSessionReportData(*db, id);
        }
        return Continuation([this, data, id, target] {
            QString error;
            if (renderSessionReportPdf(*data, target, &error)) {
                finishJob(true, tr("Report of session %1 written to %2.")
                                    .arg(id)
                                    .arg(QDir::toNativeSeparators(target)));
            } else {
                finishJob(false, error);
            }
        });
    });
}

bool SessionsPage::importForReplay(const QString& path) {
    if (m_busy) return false;
    QString source = path;
    if (source.isEmpty()) {
        source = QFileDialog::getOpenFileName(this, tr("Samples CSV to replay"), QString(),
                                              tr("CSV files (*.csv);;All files (*)"));
        if (source.isEmpty()) return false;
    }
    return startJob(tr("Reading %1…").arg(QDir::toNativeSeparators(source)), [this, source] {
        auto data = std::make_shared<ReplayData>(ReplayPlotWindow::load(source));
        return Continuation([this, data] {
            const QString message = tr("%1: %2 samples opened for replay.")
                                        .arg(QDir::toNativeSeparators(data->path))
                                        .arg(data->samples);
            auto* window = new ReplayPlotWindow(std::move(*data), this);
            m_replay = window;
            window->show();
            finishJob(true, message);
        });
    });
}

bool SessionsPage::archiveSessionsBefore(const QDate& beforeDate, const QString& dir) {
    if (!m_context.database() || !m_context.user() || m_busy) return false;
    if (!m_context.can(Role::Administrator)) {
        setStatus(tr("Archiving sessions needs the administrator role."), true);
        return false;
    }
    QDate before = beforeDate;
    QString target = dir;
    const bool ask = !before.isValid() || target.isEmpty();
    if (!before.isValid()) {
        QDialog dialog(this);
        dialog.setWindowTitle(tr("Archive older sessions"));
        auto* form = new QFormLayout(&dialog);
        auto* date = new QDateEdit(QDate::currentDate().addYears(-1), &dialog);
        date->setObjectName(QStringLiteral("archiveBefore"));
        date->setCalendarPopup(true);
        date->setMaximumDate(QDate::currentDate());
        form->addRow(tr("Sessions started &before:"), date);
        auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
        form->addRow(box);
        connect(box, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
        connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
        if (dialog.exec() != QDialog::Accepted) return false;
        before = date->date();
    }
    if (target.isEmpty()) {
        target = QFileDialog::getExistingDirectory(this, tr("Archive folder"));
        if (target.isEmpty()) return false;
    }
    if (before > QDate::currentDate()) {
        setStatus(tr("Archive: the date %1 is in the future (today or earlier).")
                      .arg(QLocale().toString(before, QLocale::ShortFormat)),
                  true);
        return false;
    }
    if (ask) {
        int count = 0;
        try {
            RecordStore* store = m_context.records();
            if (store)
                count = static_cast<int>(
                    sessionsToArchive(*m_context.database(), *store, before).size());
        } catch (const RecordsError& error) {
            setStatus(error.message(), true);
            return false;
        }
        if (QMessageBox::question(
                this, tr("Archive older sessions"),
                tr("Move the samples of %n session(s) started before %1 into %2? The sessions, "
                   "their metrics and events stay in the records.",
                   nullptr, count)
                    .arg(QLocale().toString(before, QLocale::ShortFormat),
                         QDir::toNativeSeparators(target))) != QMessageBox::Yes) {
            return false;
        }
    }
    const DatabaseLocation location = m_context.database()->location();
    const User actor = *m_context.user();
    return startJob(tr("Archiving sessions started before %1…")
                        .arg(QLocale().toString(before, QLocale::ShortFormat)),
                    [this, location, actor, before, target] {
                        const std::unique_ptr<Database> db =
                            Database::open(location, Database::OpenMode::OpenExisting);
                        RecordStore store(*db);
                        const auto done = archiveSessions(
                            *db, store, actor, before, target, [this](int n, int total, qint64 id) {
                                QMetaObject::invokeMethod(
                                    this,
                                    [this, n, total, id] {
                                        m_busyBar->setRange(0, std::max(total, 1));
                                        m_busyBar->setValue(n);
                                        if (id != 0) {
                                            setStatus(tr("Archiving session %1 (%2 of %3)…")
                                                          .arg(id)
                                                          .arg(n + 1)
                                                          .arg(total),
                                                      false);
                                        }
                                    },
                                    Qt::QueuedConnection);
                            });
                        const int count = static_cast<int>(done.size());
                        return Continuation([this, count, target] {
                            reload();
                            finishJob(true, tr("%n session(s) archived to %1.", nullptr, count)
                                                .arg(QDir::toNativeSeparators(target)));
                        });
                    });
}

bool SessionsPage::restoreFromArchive(const QString& file) {
    if (!m_context.database() || !m_context.user() || m_busy) return false;
    if (!m_context.can(Role::Administrator)) {
        setStatus(tr("Restoring sessions needs the administrator role."), true);
        return false;
    }
    QString source = file;
    if (source.isEmpty()) {
        source = QFileDialog::getOpenFileName(
            this, tr("Session archive to restore"), QString(),
            tr("SoftCPM archives (*%1);;All files (*)").arg(QLatin1String(kArchiveFileSuffix)));
        if (source.isEmpty()) return false;
    }
    const DatabaseLocation location = m_context.database()->location();
    const User actor = *m_context.user();
    return startJob(tr("Restoring %1…").arg(QDir::toNativeSeparators(source)),
                    [this, location, actor, source] {
                        const std::unique_ptr<Database> db =
                            Database::open(location, Database::OpenMode::OpenExisting);
                        RecordStore store(*db);
                        const qint64 id = restoreSession(*db, store, actor, source);
                        return Continuation([this, id, source] {
                            reload();
                            finishJob(true, tr("The samples of session %1 were restored from %2.")
                                                .arg(id)
                                                .arg(QDir::toNativeSeparators(source)));
                        });
                    });
}

}  // namespace softcpm
