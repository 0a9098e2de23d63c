#pragma once
/// @file PasswordHasher.h
/// Slow salted password hashes: PBKDF2-HMAC-SHA256 (OpenSSL's PKCS5_PBKDF2_HMAC) with a 16-byte
/// random salt per password, stored as "pbkdf2-sha256$ITERATIONS$SALT_BASE64$HASH_BASE64", so
/// each hash keeps the count it was made with and an older, cheaper one still verifies (and is
/// replaced at the next successful login, RecordStore::authenticate). Any thread.

#include <QString>

namespace softcpm {

class PasswordHasher {
public:
    static constexpr int kIterations = 600000;      ///< for new hashes (OWASP's 2023 figure)
    static constexpr int kMinIterations = 100000;   ///< a stored hash with fewer is refused
    static constexpr int kMaxIterations = 5000000;  ///< more: a tampered row, refused

    /// A new hash of @p password with a fresh random salt at iterations(). Any thread.
    static QString hash(const QString& password);
    /// A new hash at @p iterations (kMinIterations..kMaxIterations, or the test count). Any
    /// thread.
    static QString hash(const QString& password, int iterations);
    /// True when @p password matches @p stored (constant-time comparison of the derived keys);
    /// false for a malformed or too weak stored hash. Any thread.
    static bool verify(const QString& password, const QString& stored);
    /// The iteration count of a stored hash; 0 when malformed. Any thread.
    static int storedIterations(const QString& stored);
    /// True when @p stored was made with fewer iterations than new hashes get. Any thread.
    static bool needsUpgrade(const QString& stored);
    /// Spends the same time as verify() on a dummy hash, so that an unknown login answers as
    /// slowly as a wrong password. Any thread.
    static void burnVerifyTime(const QString& password);
    /// The count for new hashes: kIterations unless a TestIterations is alive. Any thread.
    static int iterations();

    /// For tests only: while alive, new hashes use @p iterations and stored hashes down to
    /// that count verify, so that a test suite creating dozens of users does not spend minutes
    /// in PBKDF2. Production code never creates one. Not nestable; the test's main thread.
    class TestIterations {
    public:
        explicit TestIterations(int iterations);
        ~TestIterations();
        TestIterations(const TestIterations&) = delete;
        TestIterations& operator=(const TestIterations&) = delete;
    };
};

}  // namespace softcpm
