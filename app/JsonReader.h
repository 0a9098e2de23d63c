#pragma once
/// @file JsonReader.h
/// Strict reading of SoftCPM's JSON input files: every key must be known, of the right type
/// and in range, and every message names the file, the key and what is allowed.

#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/ParameterSpec.h"

namespace softcpm {

/// A rejected input file. what() is the full message for the user.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Longest key or value (in characters) a message quotes; a longer one is cut with "...", so
/// that a 1 MB key is never echoed back.
constexpr int kMaxEchoedChars = 64;

/// Longest "description" (free text) a file may carry, in characters.
constexpr int kMaxDescriptionChars = 2000;

/// @p text cut to kMaxEchoedChars characters with "..." appended when cut. Any thread.
QString elidedForMessage(const QString& text);

/// Parses a whole file into a JSON object with StrictJsonParser (duplicate keys, non-JSON
/// numbers and the like refused with file, line, column and key); throws InputError, also when
/// the file is missing or not an object. Any thread but the real-time loop.
QJsonObject readJsonObjectFile(const QString& path);

/// Reads the keys of one JSON object, remembering which were used so that finish() can refuse
/// unknown ones. Not thread-safe; off the loop.
class JsonObjectReader {
public:
    /// @param file the file name for messages; @param path the key path of this object ("" at
    /// the top level, "controller" or "disturbance.steps[2]" below).
    JsonObjectReader(QJsonObject object, QString file, QString path);

    bool has(const QString& key) const { return m_object.contains(key); }

    /// A number within [minValue, maxValue]; the default when absent (nullopt = required).
    double number(const QString& key, double minValue, double maxValue,
                  std::optional<double> fallback = std::nullopt, const QString& unit = {});
    /// A number checked against a parameter spec (name, unit, range, integrality).
    double number(const QString& key, const ParameterSpec& spec);
    /// A whole number within [minValue, maxValue].
    long long integer(const QString& key, long long minValue, long long maxValue,
                      std::optional<long long> fallback = std::nullopt);
    /// true or false; the default when absent (nullopt = required).
    bool boolean(const QString& key, std::optional<bool> fallback = std::nullopt);
    /// A string that must be one of @p allowed.
    QString choice(const QString& key, const QStringList& allowed,
                   std::optional<QString> fallback = std::nullopt);
    /// A non-empty string of at most @p maxLength characters; the default when absent
    /// (nullopt = required).
    QString text(const QString& key, int maxLength, std::optional<QString> fallback = std::nullopt);
    /// Optional free text (a "description"): a string, possibly empty, of at most @p maxLength
    /// characters; empty when absent.
    QString freeText(const QString& key, int maxLength);
    /// An array of numbers, each within [minValue, maxValue] (empty when absent).
    std::vector<double> numbers(const QString& key, double minValue, double maxValue,
                                const QString& unit = {});
    /// Element @p index of the array @p array read from @p key, which must be an object.
    QJsonObject objectAt(const QJsonArray& array, int index, const QString& key) const;
    /// A nested object (empty when absent and optional).
    QJsonObject object(const QString& key, bool required = false);
    /// A nested array (empty when absent and optional).
    QJsonArray array(const QString& key, bool required = false);

    /// Path of a child key, for nested readers and messages.
    QString childPath(const QString& key) const;
    /// The file name given at construction.
    const QString& file() const { return m_file; }

    /// Throws if the object has a key that was never read, listing the allowed keys.
    void finish(const QStringList& alsoAllowed = {}) const;

    /// Throws InputError "<file>: '<key path>' <message>".
    [[noreturn]] void fail(const QString& key, const QString& message) const;

private:
    const QJsonValue& valueOf(const QString& key);

    QJsonObject m_object;
    QString m_file;
    QString m_path;
    QStringList m_used;
    QJsonValue m_current;
};

}  // namespace softcpm
