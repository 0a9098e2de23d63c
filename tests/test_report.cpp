// The PDF session report (issue 13, item 6) as a clinic files it: every page names the patient
// (record number and name), the session (id and date) and says "Page N of M"; an aborted
// session's cause and time are on page 1 in words; results carry human names and units; no
// label is cut. Checked on the text of each page (pdftotext from poppler-utils) of a short, a
// long (several pages of events) and an aborted session, rendered on the offscreen platform.
//
// With SOFTCPM_REPORT_SAMPLES_DIR set, the three PDFs are also written there
// (scripts/report-samples.sh turns them into the PNGs in docs/report/).

#include <QDir>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>
#include <cmath>
#include <numbers>

#include "ui/SessionReport.h"

using namespace softcpm;

namespace {

/// A series of @p seconds at 1 kHz reduced like the report's loader does.
ReportSeries series(double seconds, double amplitude, double hz, double offset = 0.0) {
    const auto samples = static_cast<std::uint64_t>(seconds * 1000.0);
    MinMaxDecimator decimator(std::max<std::uint64_t>(1, samples / 2000));
    for (std::uint64_t k = 0; k < samples; ++k) {
        const double t = static_cast<double>(k) * 0.001;
        decimator.add(t, offset + amplitude * std::sin(2.0 * std::numbers::pi * hz * t));
    }
    return decimator.finish();
}

RecordedEvent recordedEvent(double timeS, const char* kind, const char* cause, double value = NAN,
                            double limit = NAN, int channel = 0) {
    RecordedEvent e;
    e.timeS = timeS;
    e.kind = QString::fromLatin1(kind);
    e.cause = QString::fromLatin1(cause);
    e.fromState = e.toState = QStringLiteral("running");
    e.value = value;
    e.limit = limit;
    e.channel = channel;
    return e;
}

/// A simulated session of @p seconds for patient R-2026-0042 with @p events.
SessionReportData sessionData(qint64 id, double seconds, SessionStatus status,
                              std::vector<RecordedEvent> events) {
    SessionReportData d;
    SessionRecord& s = d.session;
    s.id = id;
    s.patientId = 7;
    s.device = QStringLiteral("SIMULATION");
    s.simulation = true;
    s.station = QStringLiteral("cpm-station-2");
    s.controllerKind = QStringLiteral("ASTFC");
    s.gainSetName = QStringLiteral("knee default");
    s.programVersion =
        QStringLiteral("1.5.0 (a long build tag that needs a second line 0123456789)");
    s.startedAt = QDateTime(QDate(2026, 12, 14), QTime(9, 30, 0), Qt::UTC);
    s.endedAt = s.startedAt.addSecs(static_cast<qint64>(seconds / 40.0) + 1);  // faster than real
    s.status = status;
    s.cpmSettings = QJsonObject{{"lower_deg", -20.0},
                                {"upper_deg", 25.0},
                                {"speed_deg_per_s", 5.0},
                                {"acceleration_deg_per_s2", 20.0},
                                {"reverse_on_load_threshold_nm", 4.5},
                                {"reverse_on_load", true},
                                {"pause_lower_s", 1.0},
                                {"patient_stop_reaction", "stop"}};
    s.gains = QJsonObject{{"slope_per_s", 6.0},
                          {"nominal_gain_deg_per_s2_per_bar", 61.25},
                          {"fuzzy_input_scale_s_per_deg", 0.0125},
                          {"velocity_bandwidth_hz", 25.0}};
    s.metrics =
        QJsonObject{{"samples", seconds * 1000.0},
                    {"duration_s", seconds},
                    {"running_s", seconds - 12.25},
                    {"cycles_done", std::floor(seconds / 20.0)},
                    {"min_angle_deg", -19.87654},
                    {"max_angle_deg", 24.91234},
                    {"range_reached_deg", 44.78888},
                    {"rms_error_deg", 0.412345},
                    {"max_abs_error_deg", 1.234567},
                    {"peak_load_nm", 3.21},
                    {"mean_abs_load_nm", 0.7777},
                    {"reverse_on_load_count", 2},
                    {"patient_stops", 0},
                    {"faults", status == SessionStatus::Aborted ? 1 : 0},
                    {"final_state", status == SessionStatus::Aborted ? "safe_stop" : "done"}};
    s.sampleCount = static_cast<qint64>(seconds * 1000.0);
    d.userLogin = QStringLiteral("tina");
    d.userName = QStringLiteral("Tina Therapist");
    Patient p;
    p.id = 7;
    p.recordNumber = QStringLiteral("R-2026-0042");
    p.name = QStringLiteral("Maximiliane Wilhelmina von Hohenberg-Sigmaringen");
    p.dateOfBirth = QDate(1961, 3, 9);
    p.joint = QStringLiteral("knee");
    p.side = QStringLiteral("left");
    d.patient = p;
    Prescription rx;
    rx.lowerDeg = -20;
    rx.upperDeg = 30;
    rx.maxSpeedDegPerS = 10;
    rx.sessionMinutes = 30;
    rx.validFrom = QDate(2026, 12, 1);
    d.prescription = rx;
    d.events = std::move(events);
    d.reference = series(seconds, 22.0, 0.05);
    d.angle = series(seconds, 22.3, 0.05);
    d.error = series(seconds, 0.4, 0.7);
    d.pressureA = series(seconds, 1.2, 0.05, 2.9);
    d.pressureB = series(seconds, -1.2, 0.05, 2.9);
    d.samples = static_cast<std::uint64_t>(seconds * 1000.0);
    return d;
}

int pageCount(const QString& pdf) {
    QProcess info;
    info.start(QStringLiteral("pdfinfo"), {pdf});
    if (!info.waitForFinished(60000)) {
        return -1;
    }
    const QRegularExpression pages(QStringLiteral("^Pages:\\s+(\\d+)"),
                                   QRegularExpression::MultilineOption);
    const auto m = pages.match(QString::fromUtf8(info.readAllStandardOutput()));
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

QString pageText(const QString& pdf, int page) {
    QProcess text;
    text.start(QStringLiteral("pdftotext"),
               {QStringLiteral("-layout"), QStringLiteral("-f"), QString::number(page),
                QStringLiteral("-l"), QString::number(page), pdf, QStringLiteral("-")});
    if (!text.waitForFinished(60000)) {
        return {};
    }
    return QString::fromUtf8(text.readAllStandardOutput());
}

}  // namespace

class TestReport : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    /// Renders @p data, checks the header and footer of every page, returns the page texts.
    QStringList renderAndCheckPages(const SessionReportData& data, const QString& name) {
        QString path = m_dir.filePath(name + QStringLiteral(".pdf"));
        const QString samples = qEnvironmentVariable("SOFTCPM_REPORT_SAMPLES_DIR");
        if (!samples.isEmpty()) {
            QDir().mkpath(samples);
            path = QDir(samples).filePath(name + QStringLiteral(".pdf"));
        }
        QString error;
        if (!renderSessionReportPdf(data, path, &error)) {
            qWarning("%s", qPrintable(error));
            return {};
        }
        const int pages = pageCount(path);
        QStringList texts;
        for (int page = 1; page <= pages; ++page) {
            const QString text = pageText(path, page);
            // Patient and session on every page, so a loose page can be filed.
            const QString where = QStringLiteral("%1 page %2: ").arg(name).arg(page);
            if (!text.contains(QStringLiteral("R-2026-0042")) ||
                !text.contains(QStringLiteral("Session %1, 2026-12-14").arg(data.session.id)) ||
                !text.contains(QStringLiteral("Page %1 of %2").arg(page).arg(pages)) ||
                !text.simplified().contains(QStringLiteral("Maximiliane Wilhelmina"))) {
                qWarning("%s%s", qPrintable(where), qPrintable(text.left(600)));
                return {};
            }
            // No cut labels: nothing elided.
            if (text.contains(QChar(0x2026))) {
                qWarning("%san elided text", qPrintable(where));
                return {};
            }
            texts << text;
        }
        return texts;
    }

private slots:
    void initTestCase() {
        if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty() ||
            QStandardPaths::findExecutable(QStringLiteral("pdfinfo")).isEmpty()) {
            QFAIL("pdftotext and pdfinfo (poppler-utils, scripts/setup-deps.sh) are needed");
        }
        QVERIFY(m_dir.isValid());
    }

    void shortSessionHasHeaderAndPageNumberOnEveryPage() {
        const QStringList pages = renderAndCheckPages(
            sessionData(12, 95.5, SessionStatus::Completed,
                        {recordedEvent(40.0, "reverse_on_load", "none", 4.8, 4.5)}),
            QStringLiteral("short-session"));
        QVERIFY(pages.size() >= 3);  // summary, plots, events
        const QString first = pages.front().simplified();
        QVERIFY(first.contains(QStringLiteral("Completed as planned.")));
        // Results by their names, rounded, with units.
        QVERIFY2(first.contains(QStringLiteral("Tracking error (RMS) 0.41 °")), qPrintable(first));
        QVERIFY(first.contains(QStringLiteral("Range of motion reached 44.8 °")));
        QVERIFY(first.contains(QStringLiteral("Peak load torque 3.21 N·m")));
        QVERIFY(!first.contains(QStringLiteral("rms_error_deg")));
        QVERIFY(!first.contains(QStringLiteral("0.412345")));
        // Both clocks, each labelled: simulated session time and the wall clock.
        QVERIFY(first.contains(QStringLiteral("Session time (simulated) 95.5 s")));
        QVERIFY(first.contains(QStringLiteral("Wall-clock time 3.0 s")));
        QVERIFY(first.contains(QStringLiteral("Reverse on load threshold 4.5 N·m")));
        QVERIFY(first.simplified().contains(QStringLiteral("Nominal gain 61.25 °/s²")));
        const QString events = pages.back().simplified();
        QVERIFY2(events.contains(QStringLiteral("4.800 N·m")), qPrintable(events));
    }

    void longSessionRepeatsHeadersOnEveryEventsPage() {
        std::vector<RecordedEvent> events;
        for (int i = 0; i < 260; ++i) {
            events.push_back(recordedEvent(7.0 * i, i % 2 ? "resumed" : "paused", "none"));
        }
        const QStringList pages = renderAndCheckPages(
            sessionData(13, 1800.0, SessionStatus::Completed, std::move(events)),
            QStringLiteral("long-session"));
        QVERIFY2(pages.size() >= 6, qPrintable(QString::number(pages.size())));
        // The events table's header row on each of its pages.
        for (int i = 2; i < pages.size(); ++i) {
            QVERIFY2(pages[i].contains(QRegularExpression(
                         QStringLiteral("time\\s+event\\s+cause\\s+state\\s+value\\s+limit"))),
                     qPrintable(pages[i].left(400)));
        }
    }

    void abortedSessionSaysWhyAndWhenOnPageOne() {
        const QStringList pages = renderAndCheckPages(
            sessionData(14, 51.5, SessionStatus::Aborted,
                        {recordedEvent(51.234, "fault", "pressure_not_following", 0.93, 0.5, 2)}),
            QStringLiteral("aborted-session"));
        QVERIFY(!pages.isEmpty());
        const QString first = pages.front().simplified();
        QVERIFY2(first.contains(QStringLiteral(
                     "Aborted at 51.2 s of session time: pressure not following its command "
                     "(leak or stuck valve). Measured 0.930 bar, limit 0.500 bar.")),
                 qPrintable(first.left(1200)));
    }

    /// With the German translation installed, as the GUI installs it, the report is German:
    /// its strings are looked up in the context lupdate filed them under ("SessionReport";
    /// before, lupdate read the free tr() as "softcpm" and the report stayed English).
    void reportIsInTheGuisLanguage() {
        QTranslator german;
        QVERIFY(german.load(QStringLiteral(":/i18n/softcpm_de.qm")));
        QCoreApplication::installTranslator(&german);
        QString path = m_dir.filePath(QStringLiteral("german-session.pdf"));
        if (const QString samples = qEnvironmentVariable("SOFTCPM_REPORT_SAMPLES_DIR");
            !samples.isEmpty()) {
            QDir().mkpath(samples);
            path = QDir(samples).filePath(QStringLiteral("german-session.pdf"));
        }
        QString error;
        const bool rendered = renderSessionReportPdf(
            sessionData(15, 95.5, SessionStatus::Completed, {}), path, &error);
        QCoreApplication::removeTranslator(&german);
        QVERIFY2(rendered, qPrintable(error));
        const int pages = pageCount(path);
        QVERIFY(pages >= 2);
        const QString first = pageText(path, 1).simplified();
        QVERIFY2(first.contains(QStringLiteral("SoftCPM-Sitzungsbericht")), qPrintable(first));
        QVERIFY2(first.contains(QStringLiteral("Seite 1 von %1").arg(pages)), qPrintable(first));
        QVERIFY(first.contains(QStringLiteral("Wie geplant abgeschlossen.")));
        QVERIFY2(first.contains(QStringLiteral("Folgefehler (RMS) 0.41 °")), qPrintable(first));
        QVERIFY2(first.contains(QStringLiteral("Kleinster Winkel -19.9 °")), qPrintable(first));
        QVERIFY(!first.contains(QStringLiteral("Tracking error")));
        QVERIFY(!first.contains(QStringLiteral("Page 1")));
        // The translator removed, the next report is English again.
        const QString english = m_dir.filePath(QStringLiteral("english.pdf"));
        QVERIFY(renderSessionReportPdf(sessionData(15, 95.5, SessionStatus::Completed, {}), english,
                                       &error));
        QVERIFY(pageText(english, 1).contains(QStringLiteral("SoftCPM session report")));
    }
};

QTEST_MAIN(TestReport)
#include "test_report.moc"
