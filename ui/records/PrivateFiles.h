#pragma once
/// @file PrivateFiles.h
/// Files that may hold patient data: created owner-only (folders 0700, files 0600) whatever
/// the umask and whatever the mode of a file they replace, and replaced only when complete
/// (written, flushed to disk, then renamed over the old one). Errors name the file and the
/// operating system's reason.
///
/// Every function may be called from any thread.

#include <QByteArray>
#include <QString>

class QSaveFile;
class QSettings;

namespace softcpm {

/// The operating system's text for @p errnum ("Permission denied"), never "Unknown error".
QString osErrorText(int errnum);

/// Sets this process's umask to 077, so that whatever a library creates is owner-only too.
/// Call first in main(), before any thread starts (the umask is process-wide).
void useOwnerOnlyUmask();

/// Creates @p dir and its missing parents; each folder it creates is mode 0700 (existing
/// folders are left as they are). False with a message naming the folder and the reason.
bool makePrivateDirectory(const QString& dir, QString* error);

/// chmod 0600 for a file, 0700 for a folder. False with a message when @p path exists and
/// its mode cannot be changed; true when it does not exist.
bool makeOwnerOnly(const QString& path, QString* error = nullptr);

/// Makes the file behind @p settings owner-only (creating it empty, 0600, in a 0700 folder when
/// it does not exist yet), so that whatever QSettings writes later stays private: QSettings
/// replaces the file keeping its mode. False with a message.
bool makeSettingsFileOwnerOnly(const QSettings& settings, QString* error = nullptr);

/// Opens @p file (a QSaveFile: it writes a temporary file and renames it on commit) for
/// writing, owner-only. False with a message naming the file and the reason.
bool openPrivateSaveFile(QSaveFile& file, QString* error);

/// Commits @p file (flush, fsync, rename over the old file). False with a message; the old
/// file is then unchanged.
bool commitPrivateSaveFile(QSaveFile& file, QString* error);

/// Writes @p bytes to @p path as a complete owner-only file (openPrivateSaveFile, write,
/// commitPrivateSaveFile). False with a message; the old file is then unchanged.
bool writePrivateFile(const QString& path, const QByteArray& bytes, QString* error);

/// A file written in pieces (a session's samples as they come) to PATH.partial, owner-only,
/// and renamed to PATH by commit() after fsync. A crash leaves PATH.partial, which says it is
/// incomplete; an old PATH stays as it was until the new one is complete. Destroyed without
/// commit(), it removes PATH.partial. One thread at a time.
class PrivateFileWriter {
public:
    explicit PrivateFileWriter(const QString& path);
    ~PrivateFileWriter();
    PrivateFileWriter(const PrivateFileWriter&) = delete;
    PrivateFileWriter& operator=(const PrivateFileWriter&) = delete;

    /// Appends @p bytes; false (and error() set) once anything failed.
    bool write(const QByteArray& bytes);
    /// fsync, close, rename to the final path, fsync of the folder. False with a message.
    bool commit(QString* error);
    /// True while nothing failed.
    bool ok() const { return m_error.isEmpty(); }
    /// The first failure, naming the file and the reason; empty while ok().
    const QString& error() const { return m_error; }

private:
    void fail(const QString& what, int errnum);
    QString m_path;
    QString m_partialPath;
    int m_fd = -1;
    bool m_committed = false;
    QString m_error;
};

}  // namespace softcpm
