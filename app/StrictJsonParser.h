#pragma once
/// @file StrictJsonParser.h
/// The one JSON parser of SoftCPM's input files: RFC 8259 and nothing more. Qt's
/// QJsonDocument::fromJson lets the last of two equal keys win and takes some non-JSON
/// numbers; a file that says "duration_s" twice must be refused, not read as the later one.

#include <QByteArray>
#include <QJsonValue>
#include <QString>

namespace softcpm {

/// Parses JSON text strictly. Refused, each with "<file>:<line>:<column>: <what>" and the key
/// path where the fault is ("disturbance.steps[2].time_s"), keys and values cut to
/// kMaxEchoedChars characters:
/// - a key that appears twice in one object (with the line of the first);
/// - numbers outside the JSON grammar (`.5`, `1.`, `+1`, `01`, `0x1F`, `NaN`, `Infinity`) or
///   beyond a double's range (`1e400`);
/// - strings with raw control characters, unknown escapes, unpaired surrogates or invalid
///   UTF-8; comments, trailing commas, single quotes, bare words;
/// - anything after the top-level value, and nesting deeper than kMaxDepth.
/// A UTF-8 byte order mark at the start is skipped (RFC 8259, section 8.1).
/// Reentrant; any thread, never on the real-time loop.
class StrictJsonParser {
public:
    /// Nesting limit (objects and arrays), far above any SoftCPM file, so that a hostile
    /// "[[[[..." cannot exhaust the stack.
    static constexpr int kMaxDepth = 64;

    /// @param file the file name used in messages.
    StrictJsonParser(const QByteArray& text, QString file);

    /// The top-level value. Throws InputError (app/JsonReader.h) as described above.
    QJsonValue parse();

private:
    QJsonValue parseValue(const QString& path, int depth);
    QJsonValue parseObject(const QString& path, int depth);
    QJsonValue parseArray(const QString& path, int depth);
    QString parseString(const QString& path);
    double parseNumber(const QString& path);
    void parseLiteral(const char* word, const QString& path);
    void appendUtf8Sequence(QByteArray& out, const QString& path);
    void skipWhitespace();
    bool atEnd() const { return m_pos >= m_text.size(); }
    char peek() const { return atEnd() ? '\0' : m_text[m_pos]; }
    /// The run of characters a number or bare word at m_pos consists of, for messages.
    QString tokenAt(qsizetype pos) const;
    int lineOf(qsizetype offset) const;
    [[noreturn]] void fail(qsizetype offset, const QString& path, const QString& message) const;

    const QByteArray& m_text;
    QString m_file;
    qsizetype m_pos = 0;
};

}  // namespace softcpm
