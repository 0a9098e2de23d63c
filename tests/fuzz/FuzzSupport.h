#pragma once
/// @file FuzzSupport.h
/// What the fuzz harnesses share: the readers under test take file paths, so each input is
/// written to one scratch file per process first. Used by the libFuzzer builds and by the
/// corpus replay (FuzzReplayMain.cpp) alike. One thread.

#include <unistd.h>
#include <QDir>
#include <QString>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace softcpm::fuzz {

/// Writes @p data to this process's scratch file @p name (in $TMPDIR or /tmp) and returns its
/// path. Aborts when it cannot (the harness would test nothing).
inline QString writeScratchFile(const std::uint8_t* data, std::size_t size, const char* name) {
    const std::string path =
        (QDir::tempPath() +
         QStringLiteral("/softcpm-fuzz-%1-%2").arg(::getpid()).arg(QString::fromLatin1(name)))
            .toStdString();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) ||
        std::fclose(f) != 0) {
        std::perror(path.c_str());
        std::abort();
    }
    return QString::fromStdString(path);
}

}  // namespace softcpm::fuzz
