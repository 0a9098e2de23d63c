#include "ui/records/RecordTypes.h"

#include <array>
#include <utility>

namespace softcpm {

namespace {

constexpr std::array<std::pair<Role, const char*>, 3> kRoleNames{{
    {Role::Therapist, "therapist"},
    {Role::Engineer, "engineer"},
    {Role::Administrator, "administrator"},
}};

constexpr std::array<std::pair<SessionStatus, const char*>, 5> kStatusNames{{
    {SessionStatus::Running, "running"},
    {SessionStatus::Completed, "completed"},
    {SessionStatus::Stopped, "stopped"},
    {SessionStatus::Aborted, "aborted"},
    {SessionStatus::Interrupted, "interrupted"},
}};

}  // namespace

QString roleName(Role role) {
    for (const auto& [value, name] : kRoleNames) {
        if (value == role) return QString::fromLatin1(name);
    }
    return QStringLiteral("therapist");
}

std::optional<Role> roleFromName(const QString& name) {
    for (const auto& [value, text] : kRoleNames) {
        if (name == QLatin1String(text)) return value;
    }
    return std::nullopt;
}

QString sessionStatusName(SessionStatus status) {
    for (const auto& [value, name] : kStatusNames) {
        if (value == status) return QString::fromLatin1(name);
    }
    return QStringLiteral("running");
}

std::optional<SessionStatus> sessionStatusFromName(const QString& name) {
    for (const auto& [value, text] : kStatusNames) {
        if (name == QLatin1String(text)) return value;
    }
    return std::nullopt;
}

QString toDbTimestamp(const QDateTime& time) {
    if (!time.isValid()) return QString();
    return time.toUTC().toString(Qt::ISODateWithMs);
}

QDateTime fromDbTimestamp(const QString& text) {
    if (text.isEmpty()) return QDateTime();
    QDateTime time = QDateTime::fromString(text, Qt::ISODateWithMs);
    if (!time.isValid()) return QDateTime();
    return time.toUTC();
}

QString toDbDate(const QDate& date) {
    return date.isValid() ? date.toString(Qt::ISODate) : QString();
}

QDate fromDbDate(const QString& text) { return QDate::fromString(text, Qt::ISODate); }

}  // namespace softcpm
