#include "app/StrictJsonParser.h"

#include <QHash>
#include <QJsonArray>
#include <QJsonObject>
#include <charconv>
#include <cmath>

#include "app/JsonReader.h"

namespace softcpm {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// Characters that may belong to a number or a bare word, for quoting the offending token.
bool isTokenChar(char c) {
    return isDigit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '.' || c == '+' ||
           c == '-' || c == '_';
}

int hexValue(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

void appendCodePoint(QByteArray& out, char32_t cp) {
    if (cp < 0x80) {
        out.append(static_cast<char>(cp));
    } else if (cp < 0x800) {
        out.append(static_cast<char>(0xC0 | (cp >> 6)));
        out.append(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
        out.append(static_cast<char>(0xE0 | (cp >> 12)));
        out.append(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.append(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
        out.append(static_cast<char>(0xF0 | (cp >> 18)));
        out.append(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
        out.append(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.append(static_cast<char>(0x80 | (cp & 0x3F)));
    }
}

QString keyPath(const QString& path, const QString& key) {
    const QString shown = elidedForMessage(key);
    return path.isEmpty() ? shown : path + QLatin1Char('.') + shown;
}

}  // namespace

StrictJsonParser::StrictJsonParser(const QByteArray& text, QString file)
    : m_text(text), m_file(std::move(file)) {}

QJsonValue StrictJsonParser::parse() {
    m_pos = m_text.startsWith("\xEF\xBB\xBF") ? 3 : 0;
    skipWhitespace();
    if (atEnd()) {
        fail(m_pos, QString(), QStringLiteral("empty file: a JSON value was expected"));
    }
    const QJsonValue value = parseValue(QString(), 0);
    skipWhitespace();
    if (!atEnd()) {
        fail(m_pos, QString(),
             QStringLiteral("unexpected '%1' after the end of the JSON value").arg(tokenAt(m_pos)));
    }
    return value;
}

void StrictJsonParser::skipWhitespace() {
    while (!atEnd()) {
        const char c = m_text[m_pos];
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
            return;
        }
        ++m_pos;
    }
}

QJsonValue StrictJsonParser::parseValue(const QString& path, int depth) {
    const char c = peek();
    switch (c) {
        case '{':
            return parseObject(path, depth + 1);
        case '[':
            return parseArray(path, depth + 1);
        case '"':
            return parseString(path);
        case 't':
            parseLiteral("true", path);
            return true;
        case 'f':
            parseLiteral("false", path);
            return false;
        case 'n':
            parseLiteral("null", path);
            return QJsonValue(QJsonValue::Null);
        default:
            break;
    }
    if (c == '-' || c == '+' || c == '.' || isDigit(c)) {
        return parseNumber(path);
    }
    if (atEnd()) {
        fail(m_pos, path, QStringLiteral("the file ends where a value was expected"));
    }
    const QString token = tokenAt(m_pos);
    if (token == QLatin1String("NaN") || token == QLatin1String("Infinity")) {
        fail(m_pos, path, QStringLiteral("%1 is not a JSON number").arg(token));
    }
    if (c == '\'') {
        fail(m_pos, path, QStringLiteral("strings take double quotes \"...\", not single quotes"));
    }
    fail(m_pos, path,
         QStringLiteral("'%1' is not a JSON value (a number, \"string\", true, false, null, "
                        "{...} or [...])")
             .arg(token.isEmpty() ? QString(QLatin1Char(c)) : token));
}

QJsonValue StrictJsonParser::parseObject(const QString& path, int depth) {
    if (depth > kMaxDepth) {
        fail(m_pos, path, QStringLiteral("nested deeper than %1 levels").arg(kMaxDepth));
    }
    ++m_pos;  // '{'
    QJsonObject object;
    QHash<QString, qsizetype> keyOffsets;
    skipWhitespace();
    if (peek() == '}') {
        ++m_pos;
        return object;
    }
    for (;;) {
        skipWhitespace();
        if (peek() != '"') {
            fail(m_pos, path,
                 peek() == '}' ? QStringLiteral("a comma before '}' is not allowed")
                               : QStringLiteral("a key in double quotes was expected"));
        }
        const qsizetype keyOffset = m_pos;
        const QString key = parseString(path);
        const QString childPath = keyPath(path, key);
        if (const auto first = keyOffsets.constFind(key); first != keyOffsets.constEnd()) {
            fail(keyOffset, childPath,
                 QStringLiteral("the key appears twice in one object (first at line %1); each key "
                                "may appear only once")
                     .arg(lineOf(*first)));
        }
        keyOffsets.insert(key, keyOffset);
        skipWhitespace();
        if (peek() != ':') {
            fail(m_pos, childPath, QStringLiteral("':' was expected after the key"));
        }
        ++m_pos;
        skipWhitespace();
        object.insert(key, parseValue(childPath, depth));
        skipWhitespace();
        if (peek() == ',') {
            ++m_pos;
            continue;
        }
        if (peek() == '}') {
            ++m_pos;
            return object;
        }
        fail(m_pos, childPath, QStringLiteral("',' or '}' was expected"));
    }
}

QJsonValue StrictJsonParser::parseArray(const QString& path, int depth) {
    if (depth > kMaxDepth) {
        fail(m_pos, path, QStringLiteral("nested deeper than %1 levels").arg(kMaxDepth));
    }
    ++m_pos;  // '['
    QJsonArray array;
    skipWhitespace();
    if (peek() == ']') {
        ++m_pos;
        return array;
    }
    for (;;) {
        skipWhitespace();
        const QString elementPath = QStringLiteral("%1[%2]").arg(path).arg(array.size());
        if (peek() == ']') {
            fail(m_pos, elementPath, QStringLiteral("a comma before ']' is not allowed"));
        }
        array.append(parseValue(elementPath, depth));
        skipWhitespace();
        if (peek() == ',') {
            ++m_pos;
            continue;
        }
        if (peek() == ']') {
            ++m_pos;
            return array;
        }
        fail(m_pos, elementPath, QStringLiteral("',' or ']' was expected"));
    }
}

QString StrictJsonParser::parseString(const QString& path) {
    const qsizetype start = m_pos;
    ++m_pos;  // '"'
    QByteArray utf8;
    for (;;) {
        if (atEnd()) {
            fail(start, path, QStringLiteral("the string is never closed by '\"'"));
        }
        const auto c = static_cast<unsigned char>(m_text[m_pos]);
        if (c == '"') {
            ++m_pos;
            return QString::fromUtf8(utf8);
        }
        if (c < 0x20) {
            fail(m_pos, path,
                 QStringLiteral("a control character (code %1) inside a string must be written "
                                "as an escape such as \\n")
                     .arg(c));
        }
        if (c >= 0x80) {
            appendUtf8Sequence(utf8, path);
            continue;
        }
        if (c != '\\') {
            utf8.append(static_cast<char>(c));
            ++m_pos;
            continue;
        }
        const qsizetype escape = m_pos;
        ++m_pos;
        const char e = peek();
        ++m_pos;
        switch (e) {
            case '"':
            case '\\':
            case '/':
                utf8.append(e);
                break;
            case 'b':
                utf8.append('\b');
                break;
            case 'f':
                utf8.append('\f');
                break;
            case 'n':
                utf8.append('\n');
                break;
            case 'r':
                utf8.append('\r');
                break;
            case 't':
                utf8.append('\t');
                break;
            case 'u': {
                const auto readHex4 = [&]() -> int {
                    int v = 0;
                    for (int i = 0; i < 4; ++i) {
                        const int h = atEnd() ? -1 : hexValue(m_text[m_pos]);
                        if (h < 0) {
                            fail(escape, path, QStringLiteral("\\u needs four hex digits"));
                        }
                        v = v * 16 + h;
                        ++m_pos;
                    }
                    return v;
                };
                char32_t cp = static_cast<char32_t>(readHex4());
                if (cp >= 0xDC00 && cp <= 0xDFFF) {
                    fail(escape, path, QStringLiteral("a lone low surrogate \\u%1").arg(cp, 4, 16));
                }
                if (cp >= 0xD800 && cp <= 0xDBFF) {
                    if (m_pos + 1 >= m_text.size() || m_text[m_pos] != '\\' ||
                        m_text[m_pos + 1] != 'u') {
                        fail(escape, path,
                             QStringLiteral("a high surrogate \\u%1 without its low half")
                                 .arg(cp, 4, 16));
                    }
                    m_pos += 2;
                    const auto low = static_cast<char32_t>(readHex4());
                    if (low < 0xDC00 || low > 0xDFFF) {
                        fail(escape, path,
                             QStringLiteral("a high surrogate \\u%1 without its low half")
                                 .arg(cp, 4, 16));
                    }
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                }
                appendCodePoint(utf8, cp);
                break;
            }
            default:
                fail(escape, path,
                     QStringLiteral("unknown escape '\\%1' (allowed: \\\" \\\\ \\/ \\b \\f \\n \\r "
                                    "\\t \\uXXXX)")
                         .arg(e >= 0x20 && e < 0x7F ? QString(QLatin1Char(e)) : QString()));
        }
    }
}

void StrictJsonParser::appendUtf8Sequence(QByteArray& out, const QString& path) {
    const auto lead = static_cast<unsigned char>(m_text[m_pos]);
    int length = 0;
    char32_t cp = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
        cp = lead & 0x1F;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        cp = lead & 0x0F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        cp = lead & 0x07;
    } else {
        fail(m_pos, path, QStringLiteral("invalid UTF-8 (the file must be UTF-8 text)"));
    }
    if (m_pos + length > m_text.size()) {
        fail(m_pos, path, QStringLiteral("invalid UTF-8 (the file must be UTF-8 text)"));
    }
    for (int i = 1; i < length; ++i) {
        const auto c = static_cast<unsigned char>(m_text[m_pos + i]);
        if ((c & 0xC0) != 0x80) {
            fail(m_pos, path, QStringLiteral("invalid UTF-8 (the file must be UTF-8 text)"));
        }
        cp = (cp << 6) | (c & 0x3F);
    }
    const char32_t minimum = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
    if (cp < minimum || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
        fail(m_pos, path, QStringLiteral("invalid UTF-8 (the file must be UTF-8 text)"));
    }
    out.append(m_text.constData() + m_pos, length);
    m_pos += length;
}

double StrictJsonParser::parseNumber(const QString& path) {
    const qsizetype start = m_pos;
    const QString token = tokenAt(start);
    const auto refuse = [&](const QString& why) {
        fail(start, path, QStringLiteral("'%1' is not a JSON number: %2").arg(token, why));
    };
    // number = [ "-" ] ( "0" / digit1-9 *digit ) [ "." 1*digit ] [ ( "e" / "E" ) [ "-" / "+" ]
    // 1*digit ]  (RFC 8259, section 6)
    if (peek() == '+') {
        refuse(QStringLiteral("no '+' sign before a number"));
    }
    if (peek() == '-') {
        ++m_pos;
    }
    if (peek() == '.') {
        refuse(QStringLiteral("a digit is needed before the decimal point (0.5, not .5)"));
    }
    if (!isDigit(peek())) {
        refuse(QStringLiteral("a digit was expected"));
    }
    if (peek() == '0') {
        ++m_pos;
        if (peek() == 'x' || peek() == 'X') {
            refuse(QStringLiteral("hexadecimal numbers are not JSON"));
        }
        if (isDigit(peek())) {
            refuse(QStringLiteral("no leading zeros (write 7, not 07)"));
        }
    } else {
        while (isDigit(peek())) {
            ++m_pos;
        }
    }
    if (peek() == '.') {
        ++m_pos;
        if (!isDigit(peek())) {
            refuse(QStringLiteral("a digit is needed after the decimal point (1.0, not 1.)"));
        }
        while (isDigit(peek())) {
            ++m_pos;
        }
    }
    if (peek() == 'e' || peek() == 'E') {
        ++m_pos;
        if (peek() == '+' || peek() == '-') {
            ++m_pos;
        }
        if (!isDigit(peek())) {
            refuse(QStringLiteral("the exponent needs digits (1e5)"));
        }
        while (isDigit(peek())) {
            ++m_pos;
        }
    }
    if (isTokenChar(peek())) {
        refuse(QStringLiteral("unexpected '%1' in the number").arg(QLatin1Char(peek())));
    }
    double value = 0.0;
    const char* first = m_text.constData() + start;
    const char* last = m_text.constData() + m_pos;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last || !std::isfinite(value)) {
        refuse(QStringLiteral("too large or too small in magnitude for a double"));
    }
    return value;
}

void StrictJsonParser::parseLiteral(const char* word, const QString& path) {
    const qsizetype start = m_pos;
    const QString token = tokenAt(start);
    if (token != QLatin1String(word)) {
        fail(start, path,
             QStringLiteral("'%1' is not a JSON value (true, false and null are lower case and "
                            "stand alone)")
                 .arg(token));
    }
    m_pos += static_cast<qsizetype>(std::char_traits<char>::length(word));
}

QString StrictJsonParser::tokenAt(qsizetype pos) const {
    qsizetype end = pos;
    while (end < m_text.size() && isTokenChar(m_text[end])) {
        ++end;
    }
    if (end == pos && pos < m_text.size()) {
        end = pos + 1;
    }
    return elidedForMessage(QString::fromUtf8(m_text.mid(pos, end - pos)));
}

int StrictJsonParser::lineOf(qsizetype offset) const {
    int line = 1;
    for (qsizetype i = 0; i < offset && i < m_text.size(); ++i) {
        line += m_text[i] == '\n' ? 1 : 0;
    }
    return line;
}

void StrictJsonParser::fail(qsizetype offset, const QString& path, const QString& message) const {
    const int line = lineOf(offset);
    qsizetype lineStart = offset;
    while (lineStart > 0 && m_text[lineStart - 1] != '\n') {
        --lineStart;
    }
    const qsizetype column = offset - lineStart + 1;
    const QString where = path.isEmpty() ? QString() : QStringLiteral(" at '%1'").arg(path);
    throw InputError(QStringLiteral("%1:%2:%3: malformed JSON%4: %5")
                         .arg(m_file)
                         .arg(line)
                         .arg(column)
                         .arg(where, message)
                         .toStdString());
}

}  // namespace softcpm
