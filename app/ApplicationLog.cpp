#include "app/ApplicationLog.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <cstdio>
#include <mutex>

#include "ui/records/PrivateFiles.h"

namespace softcpm {

namespace {

constexpr int kKeepDays = 30;

std::mutex g_logMutex;
QString g_logDir;
QtMessageHandler g_previousHandler = nullptr;

const char* levelName(QtMsgType type) {
    switch (type) {
        case QtDebugMsg:
            return "debug";
        case QtInfoMsg:
            return "info";
        case QtWarningMsg:
            return "warning";
        case QtCriticalMsg:
            return "critical";
        case QtFatalMsg:
            return "fatal";
    }
    return "message";
}

void writeLogLine(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    {
        const std::lock_guard<std::mutex> lock(g_logMutex);
        const QDateTime now = QDateTime::currentDateTimeUtc();
        // Opened per message: a message is rare, and the file always holds what was said.
        QFile file(QDir(g_logDir).filePath(
            QStringLiteral("softcpm-%1.log").arg(now.date().toString(Qt::ISODate))));
        if (file.open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Text)) {
            // Messages may name patients: owner-only, also for a file of an older version.
            if (file.pos() == 0 ||
                file.permissions() != (QFileDevice::ReadOwner | QFileDevice::WriteOwner)) {
                file.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
            }
            file.write(
                QStringLiteral("%1 %2: %3\n")
                    .arg(now.toString(Qt::ISODateWithMs), QLatin1String(levelName(type)), message)
                    .toUtf8());
        }
    }
    if (g_previousHandler != nullptr) {
        g_previousHandler(type, context, message);
    } else {
        std::fprintf(stderr, "%s\n", message.toLocal8Bit().constData());
    }
}

}  // namespace

QString installApplicationLog() {
    const QString base = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
    const QString dir = QDir(base).filePath(QStringLiteral("logs"));
    if (!makePrivateDirectory(dir, nullptr)) {
        return QString();
    }
    makeOwnerOnly(dir);  // a folder of an older version was 0755
    const QDate oldest = QDate::currentDate().addDays(-kKeepDays);
    for (const QFileInfo& info :
         QDir(dir).entryInfoList({QStringLiteral("softcpm-*.log")}, QDir::Files)) {
        const QDate day = QDate::fromString(
            info.completeBaseName().mid(QStringLiteral("softcpm-").size()), Qt::ISODate);
        if (day.isValid() && day < oldest) {
            QFile::remove(info.absoluteFilePath());
        }
    }
    {
        const std::lock_guard<std::mutex> lock(g_logMutex);
        g_logDir = dir;
    }
    g_previousHandler = qInstallMessageHandler(&writeLogLine);
    return dir;
}

}  // namespace softcpm
