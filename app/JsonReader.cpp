#include "app/JsonReader.h"

#include <QFile>
#include <QJsonArray>
#include <cmath>

#include "app/StrictJsonParser.h"

namespace softcpm {

namespace {
QString formatNumber(double v) { return QString::number(v, 'g', 10); }
}  // namespace

QString elidedForMessage(const QString& text) {
    if (text.size() <= kMaxEchoedChars) {
        return text;
    }
    return text.left(kMaxEchoedChars) + QStringLiteral("...");
}

QJsonObject readJsonObjectFile(const QString& path) {
    QFile file(path);
    if (!file.exists()) {
        throw InputError(QStringLiteral("%1: file not found").arg(path).toStdString());
    }
    if (!file.open(QIODevice::ReadOnly)) {
        throw InputError(
            QStringLiteral("%1: cannot be read: %2").arg(path, file.errorString()).toStdString());
    }
    const QByteArray bytes = file.readAll();
    const QJsonValue value = StrictJsonParser(bytes, path).parse();
    if (!value.isObject()) {
        throw InputError(QStringLiteral("%1: the top level must be a JSON object { ... }")
                             .arg(path)
                             .toStdString());
    }
    return value.toObject();
}

JsonObjectReader::JsonObjectReader(QJsonObject object, QString file, QString path)
    : m_object(std::move(object)), m_file(std::move(file)), m_path(std::move(path)) {}

QString JsonObjectReader::childPath(const QString& key) const {
    const QString shown = elidedForMessage(key);
    return m_path.isEmpty() ? shown : m_path + QLatin1Char('.') + shown;
}

void JsonObjectReader::fail(const QString& key, const QString& message) const {
    const QString where = key.isEmpty() ? m_path : childPath(key);
    if (where.isEmpty()) {
        throw InputError(QStringLiteral("%1: %2").arg(m_file, message).toStdString());
    }
    throw InputError(QStringLiteral("%1: '%2' %3").arg(m_file, where, message).toStdString());
}

const QJsonValue& JsonObjectReader::valueOf(const QString& key) {
    if (!m_used.contains(key)) {
        m_used.append(key);
    }
    m_current = m_object.value(key);
    return m_current;
}

double JsonObjectReader::number(const QString& key, double minValue, double maxValue,
                                std::optional<double> fallback, const QString& unit) {
    const QJsonValue& v = valueOf(key);
    const QString range = QStringLiteral("between %1 and %2%3")
                              .arg(formatNumber(minValue), formatNumber(maxValue),
                                   unit.isEmpty() ? QString() : QLatin1Char(' ') + unit);
    if (v.isUndefined()) {
        if (fallback) {
            return *fallback;
        }
        fail(key, QStringLiteral("is required: a number %1").arg(range));
    }
    if (!v.isDouble()) {
        fail(key, QStringLiteral("must be a number %1").arg(range));
    }
    const double value = v.toDouble();
    if (!(value >= minValue && value <= maxValue)) {
        fail(key, QStringLiteral("must be %1 (got %2)").arg(range, formatNumber(value)));
    }
    return value;
}

double JsonObjectReader::number(const QString& key, const ParameterSpec& spec) {
    const QJsonValue& v = valueOf(key);
    if (!v.isDouble()) {
        fail(key, QStringLiteral("must be a number: %1")
                      .arg(QString::fromStdString(describeAllowedRange(spec))));
    }
    const std::string error = checkParameterValue(spec, v.toDouble());
    if (!error.empty()) {
        fail(key, QStringLiteral("rejected: %1").arg(QString::fromStdString(error)));
    }
    return v.toDouble();
}

long long JsonObjectReader::integer(const QString& key, long long minValue, long long maxValue,
                                    std::optional<long long> fallback) {
    const QJsonValue& v = valueOf(key);
    const QString range =
        QStringLiteral("a whole number between %1 and %2").arg(minValue).arg(maxValue);
    if (v.isUndefined()) {
        if (fallback) {
            return *fallback;
        }
        fail(key, QStringLiteral("is required: %1").arg(range));
    }
    const double value = v.toDouble(std::nan(""));
    if (!v.isDouble() || std::floor(value) != value || value < static_cast<double>(minValue) ||
        value > static_cast<double>(maxValue)) {
        fail(key, QStringLiteral("must be %1").arg(range));
    }
    return static_cast<long long>(value);
}

bool JsonObjectReader::boolean(const QString& key, std::optional<bool> fallback) {
    const QJsonValue& v = valueOf(key);
    if (v.isUndefined() && fallback) {
        return *fallback;
    }
    if (!v.isBool()) {
        fail(key, QStringLiteral("must be true or false"));
    }
    return v.toBool();
}

QString JsonObjectReader::choice(const QString& key, const QStringList& allowed,
                                 std::optional<QString> fallback) {
    const QJsonValue& v = valueOf(key);
    const QString list = allowed.join(QStringLiteral(", "));
    if (v.isUndefined()) {
        if (fallback) {
            return *fallback;
        }
        fail(key, QStringLiteral("is required: one of %1").arg(list));
    }
    if (!v.isString() || !allowed.contains(v.toString())) {
        fail(key, QStringLiteral("must be one of %1").arg(list));
    }
    return v.toString();
}

QString JsonObjectReader::text(const QString& key, int maxLength, std::optional<QString> fallback) {
    const QJsonValue& v = valueOf(key);
    const QString allowed = QStringLiteral("a string of 1 to %1 characters").arg(maxLength);
    if (v.isUndefined()) {
        if (fallback) {
            return *fallback;
        }
        fail(key, QStringLiteral("is required: %1").arg(allowed));
    }
    if (!v.isString() || v.toString().isEmpty() || v.toString().size() > maxLength) {
        fail(key, QStringLiteral("must be %1").arg(allowed));
    }
    return v.toString();
}

QString JsonObjectReader::freeText(const QString& key, int maxLength) {
    const QJsonValue& v = valueOf(key);
    if (v.isUndefined()) {
        return {};
    }
    if (!v.isString() || v.toString().size() > maxLength) {
        fail(key, QStringLiteral("must be a string of at most %1 characters").arg(maxLength));
    }
    return v.toString();
}

std::vector<double> JsonObjectReader::numbers(const QString& key, double minValue, double maxValue,
                                              const QString& unit) {
    const QJsonArray values = array(key);
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(values.size()));
    for (int i = 0; i < values.size(); ++i) {
        const double value = values[i].toDouble(std::nan(""));
        if (!values[i].isDouble() || !(value >= minValue && value <= maxValue)) {
            fail(QStringLiteral("%1[%2]").arg(key).arg(i),
                 QStringLiteral("must be a number between %1 and %2%3")
                     .arg(formatNumber(minValue), formatNumber(maxValue),
                          unit.isEmpty() ? QString() : QLatin1Char(' ') + unit));
        }
        out.push_back(value);
    }
    return out;
}

QJsonObject JsonObjectReader::objectAt(const QJsonArray& array, int index,
                                       const QString& key) const {
    if (!array[index].isObject()) {
        fail(QStringLiteral("%1[%2]").arg(key).arg(index),
             QStringLiteral("must be an object { ... }"));
    }
    return array[index].toObject();
}

QJsonObject JsonObjectReader::object(const QString& key, bool required) {
    const QJsonValue& v = valueOf(key);
    if (v.isUndefined() && !required) {
        return {};
    }
    if (!v.isObject()) {
        fail(key, QStringLiteral("must be an object { ... }"));
    }
    return v.toObject();
}

QJsonArray JsonObjectReader::array(const QString& key, bool required) {
    const QJsonValue& v = valueOf(key);
    if (v.isUndefined() && !required) {
        return {};
    }
    if (!v.isArray()) {
        fail(key, QStringLiteral("must be an array [ ... ]"));
    }
    return v.toArray();
}

void JsonObjectReader::finish(const QStringList& alsoAllowed) const {
    for (const QString& key : m_object.keys()) {
        if (!m_used.contains(key) && !alsoAllowed.contains(key)) {
            QStringList allowed = m_used + alsoAllowed;
            allowed.sort();
            fail(key, QStringLiteral("is not a known key here (allowed: %1)")
                          .arg(allowed.join(QStringLiteral(", "))));
        }
    }
}

}  // namespace softcpm
