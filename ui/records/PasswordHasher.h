#pragma once
/// @file PasswordHasher.h
/// Slow salted password hashes: PBKDF2-HMAC-SHA256 with a 16-byte random salt per password,
/// stored as "pbkdf2-sha256$ITERATIONS$SALT_BASE64$HASH_BASE64". Any thread.

#include <QString>

namespace softcpm {

class PasswordHasher {
public:
    static constexpr int kIterations = 120000;     ///< for new hashes
    static constexpr int kMinIterations = 100000;  ///< a stored hash with fewer is refused

    /// A new hash of @p password with a fresh random salt. Any thread.
    static QString hash(const QString& password);
    /// True when @p password matches @p stored (constant-time comparison of the derived keys);
    /// false for a malformed or too weak stored hash. Any thread.
    static bool verify(const QString& password, const QString& stored);
    /// Spends the same time as verify() on a dummy hash, so that an unknown login answers as
    /// slowly as a wrong password. Any thread.
    static void burnVerifyTime(const QString& password);
};

}  // namespace softcpm
