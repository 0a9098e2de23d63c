#pragma once
/// @file UsersPage.h
/// The administrator's user management: list the users, add one (login, name, role, password
/// twice), change a role, deactivate or activate, reset a password. The RecordStore enforces
/// the role (and keeps the last administrator); its refusals are shown next to the forms.
/// Below the list, the logins with failed sign-ins in a row (their next attempt waits, see
/// RecordStore::authenticate) and a button that clears the selected one (audited).
/// Users below the administrator role see a notice and no actions.

#include <QString>
#include <QWidget>
#include <optional>
#include <vector>

#include "ui/records/RecordTypes.h"

class QComboBox;
class QEvent;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace softcpm {

class AppContext;

/// GUI thread only.
class UsersPage final : public QWidget {
    Q_OBJECT

public:
    explicit UsersPage(AppContext& context, QWidget* parent = nullptr);

    /// Re-reads the users (keeps the selection).
    void reload();
    int userCount() const;
    bool selectUser(qint64 userId);
    qint64 selectedUserId() const;
    /// True when the list and the actions are shown (the logged-in user is an administrator).
    bool actionsVisible() const;
    /// The message of the last action (error or confirmation), and whether it was an error.
    QString message() const { return m_message; }
    bool messageIsError() const { return m_messageIsError; }

public slots:
    /// Adds the user of the "New user" form. False (reason shown) when refused.
    bool addUser();
    /// Gives the selected user the role chosen beside the list.
    bool changeRole();
    /// Deactivates the selected user when active, else activates them.
    bool toggleActive();
    /// Sets the selected user's password to the one entered twice.
    bool resetPassword();
    /// Clears the failed sign-ins of the login selected in the failures list.
    bool clearLockout();

public:
    /// Rows of the failed sign-ins list.
    int lockoutCount() const;
    /// Selects the failures row of @p login; false when it has none.
    bool selectLockout(const QString& login);

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void buildUi();
    void retranslateUi();
    void updateVisibility();
    void onSelectionChanged();
    void setMessage(const QString& text, bool error);
    QString roleLabel(Role role) const;
    std::optional<User> selectedUser() const;
    void reloadLockouts();

    AppContext& m_context;
    std::vector<User> m_users;
    QString m_message;
    bool m_messageIsError = false;

    QLabel* m_notice = nullptr;
    QWidget* m_content = nullptr;
    QTableWidget* m_table = nullptr;
    QLabel* m_messageLabel = nullptr;
    QGroupBox* m_lockoutBox = nullptr;
    QTableWidget* m_lockouts = nullptr;
    QPushButton* m_clearLockoutButton = nullptr;

    QGroupBox* m_addBox = nullptr;
    QLabel* m_loginLabel = nullptr;
    QLineEdit* m_login = nullptr;
    QLabel* m_fullNameLabel = nullptr;
    QLineEdit* m_fullName = nullptr;
    QLabel* m_roleLabel = nullptr;
    QComboBox* m_role = nullptr;
    QLabel* m_passwordLabel = nullptr;
    QLineEdit* m_password = nullptr;
    QLabel* m_repeatLabel = nullptr;
    QLineEdit* m_repeat = nullptr;
    QPushButton* m_addButton = nullptr;

    QGroupBox* m_selectedBox = nullptr;
    QLabel* m_newRoleLabel = nullptr;
    QComboBox* m_newRole = nullptr;
    QPushButton* m_roleButton = nullptr;
    QPushButton* m_activeButton = nullptr;
    QLabel* m_resetLabel = nullptr;
    QLineEdit* m_resetPassword = nullptr;
    QLabel* m_resetRepeatLabel = nullptr;
    QLineEdit* m_resetRepeat = nullptr;
    QPushButton* m_resetButton = nullptr;
};

}  // namespace softcpm
