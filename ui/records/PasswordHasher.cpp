#include "ui/records/PasswordHasher.h"

#include <openssl/evp.h>

#include <QByteArray>
#include <QRandomGenerator>
#include <QStringList>
#include <atomic>
#include <stdexcept>

namespace softcpm {

namespace {

constexpr int kSaltBytes = 16;
constexpr int kKeyBytes = 32;
const QString kScheme = QStringLiteral("pbkdf2-sha256");

/// 0: production; otherwise the count a test asked for (PasswordHasher::TestIterations).
std::atomic<int> g_testIterations{0};

int minimumIterations() {
    const int test = g_testIterations.load();
    return test > 0 && test < PasswordHasher::kMinIterations ? test
                                                             : PasswordHasher::kMinIterations;
}

QByteArray derive(const QString& password, const QByteArray& salt, int iterations) {
    const QByteArray secret = password.toUtf8();
    QByteArray key(kKeyBytes, Qt::Uninitialized);
    // OpenSSL rather than QPasswordDigestor: the same PBKDF2, about ten times faster, which is
    // what lets 600 000 iterations fit in a login (docs/benchmarks.md).
    if (PKCS5_PBKDF2_HMAC(secret.constData(), static_cast<int>(secret.size()),
                          reinterpret_cast<const unsigned char*>(salt.constData()),
                          static_cast<int>(salt.size()), iterations, EVP_sha256(), kKeyBytes,
                          reinterpret_cast<unsigned char*>(key.data())) != 1) {
        throw std::runtime_error("PBKDF2-HMAC-SHA256 failed in OpenSSL");
    }
    return key;
}

bool constantTimeEqual(const QByteArray& a, const QByteArray& b) {
    if (a.size() != b.size()) return false;
    unsigned char difference = 0;
    for (qsizetype i = 0; i < a.size(); ++i) {
        difference |= static_cast<unsigned char>(a[i] ^ b[i]);
    }
    return difference == 0;
}

}  // namespace

int PasswordHasher::iterations() {
    const int test = g_testIterations.load();
    return test > 0 ? test : kIterations;
}

QString PasswordHasher::hash(const QString& password) { return hash(password, iterations()); }

QString PasswordHasher::hash(const QString& password, int iterations) {
    if (iterations < minimumIterations() || iterations > kMaxIterations) {
        throw std::invalid_argument("PBKDF2 iteration count out of range");
    }
    QByteArray salt(kSaltBytes, Qt::Uninitialized);
    QRandomGenerator::system()->generate(salt.begin(), salt.end());
    const QByteArray key = derive(password, salt, iterations);
    return QStringLiteral("%1$%2$%3$%4")
        .arg(kScheme)
        .arg(iterations)
        .arg(QString::fromLatin1(salt.toBase64()), QString::fromLatin1(key.toBase64()));
}

int PasswordHasher::storedIterations(const QString& stored) {
    const QStringList parts = stored.split(QLatin1Char('$'));
    if (parts.size() != 4 || parts[0] != kScheme) return 0;
    bool ok = false;
    const int count = parts[1].toInt(&ok);
    return ok && count > 0 ? count : 0;
}

bool PasswordHasher::needsUpgrade(const QString& stored) {
    return storedIterations(stored) < iterations();
}

bool PasswordHasher::verify(const QString& password, const QString& stored) {
    const QStringList parts = stored.split(QLatin1Char('$'));
    const int count = storedIterations(stored);
    // The upper bound keeps a tampered row from stalling the login for minutes.
    if (count < minimumIterations() || count > kMaxIterations) return false;
    const auto salt = QByteArray::fromBase64Encoding(parts[2].toLatin1(),
                                                     QByteArray::AbortOnBase64DecodingErrors);
    const auto expected = QByteArray::fromBase64Encoding(parts[3].toLatin1(),
                                                         QByteArray::AbortOnBase64DecodingErrors);
    if (!salt || !expected || salt.decoded.size() < kSaltBytes ||
        expected.decoded.size() != kKeyBytes) {
        return false;
    }
    return constantTimeEqual(derive(password, salt.decoded, count), expected.decoded);
}

void PasswordHasher::burnVerifyTime(const QString& password) {
    static const QByteArray dummySalt(kSaltBytes, '\x5a');
    (void)derive(password, dummySalt, iterations());
}

PasswordHasher::TestIterations::TestIterations(int iterations) {
    g_testIterations.store(iterations);
}

PasswordHasher::TestIterations::~TestIterations() { g_testIterations.store(0); }

}  // namespace softcpm
