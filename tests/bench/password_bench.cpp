// Password hashing benchmark (issue 13, item 5), run by hand; numbers, never pass/fail:
//  - BM_PasswordHash: PasswordHasher::hash (OpenSSL's PBKDF2-HMAC-SHA256) at 120 000 (the old
//    count) and 600 000 iterations (new hashes): one login costs one of these.
//  - BM_PasswordHashQtDigestor: the same PBKDF2 through QPasswordDigestor, which SoftCPM used
//    before, for the ratio in the same run.
// build/default/tests/softcpm_password_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <QByteArray>
#include <QCryptographicHash>
#include <QPasswordDigestor>

#include "ui/records/PasswordHasher.h"

namespace {

using softcpm::PasswordHasher;

void BM_PasswordHash(benchmark::State& state) {
    const int iterations = static_cast<int>(state.range(0));
    for (auto _ : state) {
        benchmark::DoNotOptimize(PasswordHasher::hash(QStringLiteral("correct horse"), iterations));
    }
}
BENCHMARK(BM_PasswordHash)
    ->Arg(120000)
    ->Arg(PasswordHasher::kIterations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PasswordHashQtDigestor(benchmark::State& state) {
    const int iterations = static_cast<int>(state.range(0));
    const QByteArray salt(16, '\x5a');
    for (auto _ : state) {
        benchmark::DoNotOptimize(QPasswordDigestor::deriveKeyPbkdf2(
            QCryptographicHash::Sha256, QByteArrayLiteral("correct horse"), salt, iterations, 32));
    }
}
BENCHMARK(BM_PasswordHashQtDigestor)
    ->Arg(120000)
    ->Arg(PasswordHasher::kIterations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
