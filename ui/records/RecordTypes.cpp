#include "ui/records/RecordTypes.h"

#include <QJsonArray>
#include <QJsonValue>
#include <array>
#include <cmath>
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

bool PlanSettings::sameAs(const PlanSettings& other) const {
    return std::abs(lowerDeg - other.lowerDeg) < 0.05 &&
           std::abs(upperDeg - other.upperDeg) < 0.05 &&
           std::abs(speedDegPerS - other.speedDegPerS) < 0.05;
}

namespace {

QJsonObject planSettingsJson(const PlanSettings& s) {
    return QJsonObject{{QStringLiteral("lower_deg"), s.lowerDeg},
                       {QStringLiteral("upper_deg"), s.upperDeg},
                       {QStringLiteral("speed_deg_per_s"), s.speedDegPerS}};
}

std::optional<PlanSettings> planSettingsFromJson(const QJsonValue& value) {
    const QJsonObject o = value.toObject();
    const QJsonValue lower = o.value(QStringLiteral("lower_deg"));
    const QJsonValue upper = o.value(QStringLiteral("upper_deg"));
    const QJsonValue speed = o.value(QStringLiteral("speed_deg_per_s"));
    if (!lower.isDouble() || !upper.isDouble() || !speed.isDouble()) return std::nullopt;
    return PlanSettings{lower.toDouble(), upper.toDouble(), speed.toDouble()};
}

}  // namespace

QJsonObject SessionPlanStep::toJson() const {
    return QJsonObject{
        {QStringLiteral("plan_id"), static_cast<double>(proposal.planId)},
        {QStringLiteral("step"), proposal.step},
        {QStringLiteral("steps"), proposal.steps},
        {QStringLiteral("basis"), proposal.basis},
        {QStringLiteral("hold_reasons"), QJsonArray::fromStringList(proposal.holdReasons)},
        {QStringLiteral("based_on_session"), static_cast<double>(proposal.basedOnSessionId)},
        {QStringLiteral("proposed"), planSettingsJson(proposal.settings)},
        {QStringLiteral("accepted"), planSettingsJson(accepted)},
        {QStringLiteral("changed"), changed()},
    };
}

std::optional<SessionPlanStep> SessionPlanStep::fromJson(const QJsonObject& json) {
    const QJsonValue planId = json.value(QStringLiteral("plan_id"));
    const QJsonValue step = json.value(QStringLiteral("step"));
    const QJsonValue steps = json.value(QStringLiteral("steps"));
    const std::optional<PlanSettings> proposed = planSettingsFromJson(json.value("proposed"));
    const std::optional<PlanSettings> accepted = planSettingsFromJson(json.value("accepted"));
    if (!planId.isDouble() || planId.toDouble() < 1 || !step.isDouble() || !steps.isDouble() ||
        !proposed || !accepted) {
        return std::nullopt;
    }
    SessionPlanStep result;
    result.proposal.planId = static_cast<qint64>(planId.toDouble());
    result.proposal.step = step.toInt();
    result.proposal.steps = steps.toInt();
    result.proposal.basis = json.value(QStringLiteral("basis")).toString();
    for (const QJsonValue& reason : json.value(QStringLiteral("hold_reasons")).toArray()) {
        result.proposal.holdReasons << reason.toString();
    }
    result.proposal.basedOnSessionId =
        static_cast<qint64>(json.value(QStringLiteral("based_on_session")).toDouble());
    result.proposal.settings = *proposed;
    result.accepted = *accepted;
    return result;
}

}  // namespace softcpm
