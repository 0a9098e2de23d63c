#pragma once
/// @file LoginDialog.h
/// Login with user name and password. When the database has no user yet (first start) it
/// shows the "create the first administrator" form instead.
///
/// GUI thread only.

#include <QDialog>
#include <QElapsedTimer>
#include <QTimer>
#include <optional>

#include "ui/records/RecordTypes.h"

class QDialogButtonBox;
class QEvent;
class QFormLayout;
class QLabel;
class QLineEdit;

namespace softcpm {

class RecordStore;

class LoginDialog final : public QDialog {
    Q_OBJECT

public:
    /// Asks @p store whether any user exists and shows the matching form. GUI thread.
    explicit LoginDialog(RecordStore& store, QWidget* parent = nullptr);
    ~LoginDialog() override;

    /// The authenticated (or newly created) user after accept(); nullopt before.
    const std::optional<User>& user() const { return m_user; }
    /// True when the dialog creates the first administrator.
    bool isFirstAdministratorForm() const { return m_firstAdmin; }
    /// The message shown for the last failed attempt (empty: none).
    QString errorText() const;
    /// True while the sign-in button waits out the delay after repeated failures
    /// (RecordStore::authenticate threw LoginThrottled).
    bool isWaiting() const;

public slots:
    /// Checks the credentials (or creates the administrator); accepts on success, else shows
    /// why and keeps the dialog open.
    void submit();

protected:
    void changeEvent(QEvent* event) override;

private:
    void buildUi();
    void retranslateUi();
    void showError(const QString& text);
    void startWait(qint64 waitMs);
    void updateWait();

    RecordStore& m_store;
    std::optional<User> m_user;
    bool m_firstAdmin = false;

    QLabel* m_intro = nullptr;
    QFormLayout* m_form = nullptr;
    QLineEdit* m_login = nullptr;
    QLineEdit* m_fullName = nullptr;
    QLineEdit* m_password = nullptr;
    QLineEdit* m_repeat = nullptr;
    QLabel* m_loginLabel = nullptr;
    QLabel* m_fullNameLabel = nullptr;
    QLabel* m_passwordLabel = nullptr;
    QLabel* m_repeatLabel = nullptr;
    QLabel* m_error = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
    QTimer m_waitTimer;         ///< ticks the countdown on the sign-in button
    QElapsedTimer m_waitUntil;  ///< since the delay started
    qint64 m_waitMs = 0;
};

}  // namespace softcpm
