#include "ui/records/PrivateFiles.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QSettings>
#include <QStringList>
#include <cerrno>
#include <cstring>

namespace softcpm {

namespace {

constexpr mode_t kFileMode = S_IRUSR | S_IWUSR;
constexpr mode_t kDirMode = S_IRWXU;

QByteArray encoded(const QString& path) { return QFile::encodeName(path); }

QString failure(const QString& path, const QString& what, int errnum) {
    return QStringLiteral("%1: %2: %3").arg(path, what, osErrorText(errnum));
}

/// fsync of the folder that holds @p path, so that a rename survives a power cut.
void syncParentFolder(const QString& path) {
    const int fd = ::open(encoded(QFileInfo(path).absolutePath()).constData(),
                          O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);  // best effort: some file systems do not sync folders
        ::close(fd);
    }
}

}  // namespace

QString osErrorText(int errnum) {
    char buffer[256] = {};
    // GNU strerror_r returns the text (possibly not in buffer).
    const char* text = ::strerror_r(errnum, buffer, sizeof buffer);
    return QStringLiteral("%1 (errno %2)").arg(QString::fromLocal8Bit(text)).arg(errnum);
}

void useOwnerOnlyUmask() { ::umask(077); }

bool makePrivateDirectory(const QString& dir, QString* error) {
    const QString absolute = QDir::cleanPath(QFileInfo(dir).absoluteFilePath());
    QStringList missing;
    QString existing = absolute;
    while (!QFileInfo::exists(existing)) {
        missing.prepend(existing);
        const QString parent = QFileInfo(existing).absolutePath();
        if (parent == existing) break;
        existing = parent;
    }
    if (!QFileInfo(existing).isDir()) {
        if (error) *error = QStringLiteral("%1: exists and is not a folder").arg(existing);
        return false;
    }
    for (const QString& folder : missing) {
        if (::mkdir(encoded(folder).constData(), kDirMode) != 0 && errno != EEXIST) {
            if (error) *error = failure(folder, QStringLiteral("cannot create the folder"), errno);
            return false;
        }
        // mkdir's mode is filtered by the umask; the folder must be 0700 whatever it is.
        if (::chmod(encoded(folder).constData(), kDirMode) != 0) {
            if (error)
                *error = failure(folder, QStringLiteral("cannot restrict the folder"), errno);
            return false;
        }
    }
    return true;
}

bool makeOwnerOnly(const QString& path, QString* error) {
    struct stat st {};
    if (::stat(encoded(path).constData(), &st) != 0) return errno == ENOENT;
    const mode_t mode = S_ISDIR(st.st_mode) ? kDirMode : kFileMode;
    if ((st.st_mode & 0777) == mode) return true;
    if (::chmod(encoded(path).constData(), mode) != 0) {
        if (error) *error = failure(path, QStringLiteral("cannot make it owner-only"), errno);
        return false;
    }
    return true;
}

bool makeSettingsFileOwnerOnly(const QSettings& settings, QString* error) {
    if (settings.format() != QSettings::NativeFormat && settings.format() != QSettings::IniFormat) {
        return true;
    }
    const QString path = settings.fileName();
    if (path.isEmpty()) return true;
    if (!makePrivateDirectory(QFileInfo(path).absolutePath(), error)) return false;
    const int fd =
        ::open(encoded(path).constData(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, kFileMode);
    if (fd >= 0) {
        ::close(fd);
    } else if (errno != EEXIST) {
        if (error) *error = failure(path, QStringLiteral("cannot be created"), errno);
        return false;
    }
    return makeOwnerOnly(path, error);
}

bool openPrivateSaveFile(QSaveFile& file, QString* error) {
    if (!file.open(QIODevice::WriteOnly)) {
        if (error) {
            *error = QStringLiteral("%1: cannot be written: %2")
                         .arg(file.fileName(), file.errorString());
        }
        return false;
    }
    // The temporary file gets the mode of the file it replaces (or 0666 & ~umask): owner-only
    // before the first byte, so the renamed file is too.
    if (!file.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner)) {
        if (error) {
            *error = QStringLiteral("%1: cannot make it owner-only: %2")
                         .arg(file.fileName(), file.errorString());
        }
        file.cancelWriting();
        return false;
    }
    return true;
}

bool commitPrivateSaveFile(QSaveFile& file, QString* error) {
    if (!file.commit()) {
        if (error) {
            *error = QStringLiteral("%1: cannot be written (the old file is unchanged): %2")
                         .arg(file.fileName(), file.errorString());
        }
        return false;
    }
    syncParentFolder(file.fileName());
    return true;
}

bool writePrivateFile(const QString& path, const QByteArray& bytes, QString* error) {
    QSaveFile file(path);
    if (!openPrivateSaveFile(file, error)) return false;
    if (file.write(bytes) != bytes.size()) {
        if (error) {
            *error = QStringLiteral("%1: cannot be written (the old file is unchanged): %2")
                         .arg(path, file.errorString());
        }
        file.cancelWriting();
        return false;
    }
    return commitPrivateSaveFile(file, error);
}

// --- PrivateFileWriter --------------------------------------------------------------------------

PrivateFileWriter::PrivateFileWriter(const QString& path)
    : m_path(path), m_partialPath(path + QStringLiteral(".partial")) {
    m_fd = ::open(encoded(m_partialPath).constData(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC,
                  kFileMode);
    if (m_fd < 0) {
        fail(QStringLiteral("cannot be created"), errno);
        return;
    }
    if (::fchmod(m_fd, kFileMode) != 0) fail(QStringLiteral("cannot make it owner-only"), errno);
}

PrivateFileWriter::~PrivateFileWriter() {
    if (m_fd >= 0) ::close(m_fd);
    if (!m_committed && !m_partialPath.isEmpty()) ::unlink(encoded(m_partialPath).constData());
}

void PrivateFileWriter::fail(const QString& what, int errnum) {
    if (m_error.isEmpty()) m_error = failure(m_partialPath, what, errnum);
}

bool PrivateFileWriter::write(const QByteArray& bytes) {
    if (!ok() || m_fd < 0) return false;
    const char* data = bytes.constData();
    qsizetype left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(m_fd, data, static_cast<size_t>(left));
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(QStringLiteral("cannot be written"), errno);
            return false;
        }
        data += n;
        left -= n;
    }
    return true;
}

bool PrivateFileWriter::commit(QString* error) {
    if (ok() && m_fd >= 0 && ::fsync(m_fd) != 0) fail(QStringLiteral("cannot be flushed"), errno);
    if (m_fd >= 0) {
        if (::close(m_fd) != 0 && ok()) fail(QStringLiteral("cannot be closed"), errno);
        m_fd = -1;
    }
    // rename(2) replaces the old file in one step: readers see the old or the new, never none.
    if (ok() && ::rename(encoded(m_partialPath).constData(), encoded(m_path).constData()) != 0) {
        m_error =
            failure(m_path, QStringLiteral("cannot replace it (the old file is unchanged)"), errno);
    }
    if (!ok()) {
        if (error) *error = m_error;
        return false;
    }
    m_committed = true;
    syncParentFolder(m_path);
    return true;
}

}  // namespace softcpm
