#include "ui/UsersPage.h"

#include <QComboBox>
#include <QDateTime>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/AppContext.h"
#include "ui/records/RecordStore.h"

namespace softcpm {

namespace {

enum Column { kLoginColumn, kNameColumn, kRoleColumn, kActiveColumn, kColumnCount };

constexpr Role kRoles[] = {Role::Therapist, Role::Engineer, Role::Administrator};

QComboBox* makeRoleCombo(QWidget* parent) {
    auto* combo = new QComboBox(parent);
    for (Role role : kRoles) combo->addItem(roleName(role), static_cast<int>(role));
    return combo;
}

/// A read-only list whose rows are selected whole, one at a time.
QTableWidget* makeRowTable(int columns, const char* name, QWidget* parent) {
    auto* table = new QTableWidget(0, columns, parent);
    table->setObjectName(QLatin1String(name));
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->setVisible(false);
    table->horizontalHeader()->setStretchLastSection(true);
    table->setTabKeyNavigation(false);
    return table;
}

QLineEdit* makePasswordEdit(QWidget* parent) {
    auto* edit = new QLineEdit(parent);
    edit->setEchoMode(QLineEdit::Password);
    return edit;
}

}  // namespace

UsersPage::UsersPage(AppContext& context, QWidget* parent) : QWidget(parent), m_context(context) {
    buildUi();
    retranslateUi();
    connect(&m_context, &AppContext::userChanged, this, [this] {
        updateVisibility();
        reload();
    });
    updateVisibility();
    reload();
}

void UsersPage::buildUi() {
    auto* outer = new QVBoxLayout(this);
    m_notice = new QLabel(this);
    m_notice->setObjectName(QStringLiteral("usersNotice"));
    m_notice->setWordWrap(true);
    outer->addWidget(m_notice);

    m_content = new QWidget(this);
    m_content->setObjectName(QStringLiteral("usersContent"));
    outer->addWidget(m_content, 1);
    auto* layout = new QHBoxLayout(m_content);
    layout->setContentsMargins(0, 0, 0, 0);

    auto* left = new QVBoxLayout;
    m_table = makeRowTable(kColumnCount, "userList", m_content);
    left->addWidget(m_table, 1);
    m_messageLabel = new QLabel(m_content);
    m_messageLabel->setObjectName(QStringLiteral("usersMessage"));
    m_messageLabel->setWordWrap(true);
    m_messageLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    left->addWidget(m_messageLabel);
    m_lockoutBox = new QGroupBox(m_content);
    auto* lockoutLayout = new QVBoxLayout(m_lockoutBox);
    m_lockouts = makeRowTable(5, "lockoutList", m_lockoutBox);
    lockoutLayout->addWidget(m_lockouts);
    m_clearLockoutButton = new QPushButton(m_lockoutBox);
    m_clearLockoutButton->setObjectName(QStringLiteral("clearLockout"));
    lockoutLayout->addWidget(m_clearLockoutButton, 0, Qt::AlignRight);
    left->addWidget(m_lockoutBox);
    layout->addLayout(left, 3);

    auto* right = new QVBoxLayout;
    m_selectedBox = new QGroupBox(m_content);
    auto* selectedForm = new QFormLayout(m_selectedBox);
    m_newRoleLabel = new QLabel(m_selectedBox);
    m_newRole = makeRoleCombo(m_selectedBox);
    m_newRole->setObjectName(QStringLiteral("selectedRole"));
    m_newRoleLabel->setBuddy(m_newRole);
    m_roleButton = new QPushButton(m_selectedBox);
    m_roleButton->setObjectName(QStringLiteral("changeRole"));
    auto* roleRow = new QHBoxLayout;
    roleRow->addWidget(m_newRole, 1);
    roleRow->addWidget(m_roleButton);
    selectedForm->addRow(m_newRoleLabel, roleRow);
    m_activeButton = new QPushButton(m_selectedBox);
    m_activeButton->setObjectName(QStringLiteral("toggleActive"));
    selectedForm->addRow(QString(), m_activeButton);
    m_resetLabel = new QLabel(m_selectedBox);
    m_resetPassword = makePasswordEdit(m_selectedBox);
    m_resetPassword->setObjectName(QStringLiteral("resetPassword"));
    m_resetLabel->setBuddy(m_resetPassword);
    selectedForm->addRow(m_resetLabel, m_resetPassword);
    m_resetRepeatLabel = new QLabel(m_selectedBox);
    m_resetRepeat = makePasswordEdit(m_selectedBox);
    m_resetRepeat->setObjectName(QStringLiteral("resetRepeat"));
    m_resetRepeatLabel->setBuddy(m_resetRepeat);
    selectedForm->addRow(m_resetRepeatLabel, m_resetRepeat);
    m_resetButton = new QPushButton(m_selectedBox);
    m_resetButton->setObjectName(QStringLiteral("resetPasswordButton"));
    selectedForm->addRow(QString(), m_resetButton);
    right->addWidget(m_selectedBox);

    m_addBox = new QGroupBox(m_content);
    auto* addForm = new QFormLayout(m_addBox);
    m_loginLabel = new QLabel(m_addBox);
    m_login = new QLineEdit(m_addBox);
    m_login->setObjectName(QStringLiteral("newLogin"));
    m_login->setMaxLength(64);
    m_fullNameLabel = new QLabel(m_addBox);
    m_fullName = new QLineEdit(m_addBox);
    m_fullName->setObjectName(QStringLiteral("newFullName"));
    m_fullName->setMaxLength(200);
    m_roleLabel = new QLabel(m_addBox);
    m_role = makeRoleCombo(m_addBox);
    m_role->setObjectName(QStringLiteral("newRole"));
    m_passwordLabel = new QLabel(m_addBox);
    m_password = makePasswordEdit(m_addBox);
    m_password->setObjectName(QStringLiteral("newPassword"));
    m_repeatLabel = new QLabel(m_addBox);
    m_repeat = makePasswordEdit(m_addBox);
    m_repeat->setObjectName(QStringLiteral("newPasswordRepeat"));
    const std::pair<QLabel*, QWidget*> rows[] = {{m_loginLabel, m_login},
                                                 {m_fullNameLabel, m_fullName},
                                                 {m_roleLabel, m_role},
                                                 {m_passwordLabel, m_password},
                                                 {m_repeatLabel, m_repeat}};
    for (const auto& [label, field] : rows) {
        label->setBuddy(field);
        addForm->addRow(label, field);
    }
    m_addButton = new QPushButton(m_addBox);
    m_addButton->setObjectName(QStringLiteral("addUser"));
    addForm->addRow(QString(), m_addButton);
    right->addWidget(m_addBox);
    right->addStretch(1);
    layout->addLayout(right, 2);

    setTabOrder(m_table, m_newRole);
    setTabOrder(m_newRole, m_roleButton);
    setTabOrder(m_roleButton, m_activeButton);
    setTabOrder(m_activeButton, m_resetPassword);
    setTabOrder(m_resetPassword, m_resetRepeat);
    setTabOrder(m_resetRepeat, m_resetButton);
    setTabOrder(m_resetButton, m_login);
    setTabOrder(m_login, m_fullName);
    setTabOrder(m_fullName, m_role);
    setTabOrder(m_role, m_password);
    setTabOrder(m_password, m_repeat);
    setTabOrder(m_repeat, m_addButton);

    connect(m_table, &QTableWidget::itemSelectionChanged, this, &UsersPage::onSelectionChanged);
    connect(m_addButton, &QPushButton::clicked, this, &UsersPage::addUser);
    connect(m_roleButton, &QPushButton::clicked, this, &UsersPage::changeRole);
    connect(m_activeButton, &QPushButton::clicked, this, &UsersPage::toggleActive);
    connect(m_resetButton, &QPushButton::clicked, this, &UsersPage::resetPassword);
    connect(m_clearLockoutButton, &QPushButton::clicked, this, &UsersPage::clearLockout);
    connect(m_lockouts, &QTableWidget::itemSelectionChanged, this,
            [this] { m_clearLockoutButton->setEnabled(!m_lockouts->selectedItems().isEmpty()); });
}

QString UsersPage::roleLabel(Role role) const {
    switch (role) {
        case Role::Therapist:
            return tr("Therapist");
        case Role::Engineer:
            return tr("Engineer");
        case Role::Administrator:
            return tr("Administrator");
    }
    return {};
}

void UsersPage::retranslateUi() {
    m_notice->setText(
        tr("Only administrators manage users. Log in as an administrator to add "
           "users, change roles or reset passwords."));
    m_table->setHorizontalHeaderLabels({tr("Login"), tr("Full name"), tr("Role"), tr("Active")});
    m_table->setAccessibleName(tr("Users"));
    m_lockoutBox->setTitle(tr("Failed sign-ins in a row (from 5 on, each attempt waits longer)"));
    m_lockouts->setHorizontalHeaderLabels(
        {tr("Login"), tr("Failures"), tr("Last failure"), tr("Station"), tr("Next attempt waits")});
    m_lockouts->setAccessibleName(tr("Failed sign-ins"));
    m_clearLockoutButton->setText(tr("C&lear failures"));
    m_clearLockoutButton->setAccessibleName(tr("Clear the failed sign-ins of the selected login"));
    for (QComboBox* combo : {m_role, m_newRole}) {
        for (int i = 0; i < combo->count(); ++i) {
            combo->setItemText(i, roleLabel(static_cast<Role>(combo->itemData(i).toInt())));
        }
    }
    m_selectedBox->setTitle(tr("Selected user"));
    m_newRoleLabel->setText(tr("R&ole:"));
    m_newRole->setAccessibleName(tr("Role of the selected user"));
    m_roleButton->setText(tr("&Change role"));
    m_roleButton->setAccessibleName(tr("Change role"));
    const std::optional<User> selected = selectedUser();
    m_activeButton->setText(selected && !selected->active ? tr("Acti&vate") : tr("&Deactivate"));
    m_activeButton->setAccessibleName(m_activeButton->text().remove(QLatin1Char('&')));
    m_resetLabel->setText(tr("New pass&word:"));
    m_resetPassword->setAccessibleName(tr("New password of the selected user"));
    m_resetPassword->setToolTip(tr("At least 8 characters"));
    m_resetRepeatLabel->setText(tr("Rep&eat:"));
    m_resetRepeat->setAccessibleName(tr("New password again"));
    m_resetButton->setText(tr("Re&set password"));
    m_resetButton->setAccessibleName(tr("Reset password"));

    m_addBox->setTitle(tr("New user"));
    m_loginLabel->setText(tr("&Login:"));
    m_login->setAccessibleName(tr("Login"));
    m_login->setToolTip(tr("1 to 64 characters: letters, digits, dot, underscore, hyphen"));
    m_fullNameLabel->setText(tr("Full &name:"));
    m_fullName->setAccessibleName(tr("Full name"));
    m_roleLabel->setText(tr("&Role:"));
    m_role->setAccessibleName(tr("Role of the new user"));
    m_passwordLabel->setText(tr("&Password:"));
    m_password->setAccessibleName(tr("Password"));
    m_password->setToolTip(tr("At least 8 characters"));
    m_repeatLabel->setText(tr("Password &again:"));
    m_repeat->setAccessibleName(tr("Password again"));
    m_addButton->setText(tr("Add &user"));
    m_addButton->setAccessibleName(tr("Add user"));
    m_messageLabel->setAccessibleName(tr("User management message"));
}

void UsersPage::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        reload();
    }
}

void UsersPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    reload();
}

bool UsersPage::actionsVisible() const { return !m_content->isHidden(); }

void UsersPage::updateVisibility() {
    const bool admin = m_context.records() != nullptr && m_context.can(Role::Administrator);
    m_content->setVisible(admin);
    m_notice->setVisible(!admin);
}

void UsersPage::setMessage(const QString& text, bool error) {
    m_message = text;
    m_messageIsError = error;
    m_messageLabel->setText(text);
    m_messageLabel->setStyleSheet(error ? QStringLiteral("color: #b00020; font-weight: bold;")
                                        : QStringLiteral("color: #1b5e20;"));
}

void UsersPage::reload() {
    const qint64 selected = selectedUserId();
    m_users.clear();
    if (m_context.records() && m_context.can(Role::Administrator)) {
        try {
            m_users = m_context.records()->users();
        } catch (const RecordsError& error) {
            setMessage(error.message(), true);
        }
    }
    {
        const QSignalBlocker blocker(m_table);
        m_table->clearContents();
        m_table->setRowCount(static_cast<int>(m_users.size()));
        for (int row = 0; row < static_cast<int>(m_users.size()); ++row) {
            const User& user = m_users[static_cast<std::size_t>(row)];
            auto* login = new QTableWidgetItem(user.login);
            login->setData(Qt::UserRole, user.id);
            m_table->setItem(row, kLoginColumn, login);
            m_table->setItem(row, kNameColumn, new QTableWidgetItem(user.fullName));
            m_table->setItem(row, kRoleColumn, new QTableWidgetItem(roleLabel(user.role)));
            auto* active = new QTableWidgetItem(user.active ? tr("yes") : tr("no"));
            if (!user.active) {
                for (int column = 0; column < kColumnCount - 1; ++column) {
                    m_table->item(row, column)->setForeground(QColor(130, 130, 130));
                }
            }
            m_table->setItem(row, kActiveColumn, active);
            if (user.id == selected) m_table->selectRow(row);
        }
    }
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setStretchLastSection(true);
    onSelectionChanged();
    reloadLockouts();
}

void UsersPage::reloadLockouts() {
    std::vector<LoginFailures> rows;
    if (m_context.records() && m_context.user() && m_context.can(Role::Administrator)) {
        try {
            rows = m_context.records()->loginFailures(*m_context.user());
        } catch (const RecordsError& error) {
            setMessage(error.message(), true);
        }
    }
    const QSignalBlocker blocker(m_lockouts);
    m_lockouts->clearContents();
    m_lockouts->setRowCount(static_cast<int>(rows.size()));
    const QDateTime now = QDateTime::currentDateTimeUtc();
    for (int row = 0; row < static_cast<int>(rows.size()); ++row) {
        const LoginFailures& f = rows[static_cast<std::size_t>(row)];
        const QString waits = f.nextAttempt.isValid() && f.nextAttempt > now
                                  ? tr("%1 s").arg((now.msecsTo(f.nextAttempt) + 999) / 1000)
                                  : tr("no");
        const QString cells[] = {
            f.login, QString::number(f.failures),
            QLocale().toString(f.lastFailure.toLocalTime(), QLocale::ShortFormat), f.station,
            waits};
        for (int column = 0; column < 5; ++column) {
            m_lockouts->setItem(row, column, new QTableWidgetItem(cells[column]));
        }
    }
    m_lockouts->resizeColumnsToContents();
    m_lockouts->horizontalHeader()->setStretchLastSection(true);
    m_clearLockoutButton->setEnabled(!m_lockouts->selectedItems().isEmpty());
}

int UsersPage::lockoutCount() const { return m_lockouts->rowCount(); }

bool UsersPage::selectLockout(const QString& login) {
    for (int row = 0; row < m_lockouts->rowCount(); ++row) {
        if (m_lockouts->item(row, 0)->text() == login) {
            m_lockouts->selectRow(row);
            return true;
        }
    }
    return false;
}

bool UsersPage::clearLockout() {
    const QList<QTableWidgetItem*> items = m_lockouts->selectedItems();
    if (items.isEmpty() || !m_context.records() || !m_context.user()) {
        setMessage(tr("Select a login in the failed sign-ins list first."), true);
        return false;
    }
    const QString login = m_lockouts->item(items.first()->row(), 0)->text();
    try {
        m_context.records()->clearLoginFailures(*m_context.user(), login);
    } catch (const RecordsError& error) {
        setMessage(error.message(), true);
        return false;
    }
    setMessage(tr("Failed sign-ins of %1 cleared.").arg(login), false);
    reloadLockouts();
    return true;
}

int UsersPage::userCount() const { return m_table->rowCount(); }

bool UsersPage::selectUser(qint64 userId) {
    for (int row = 0; row < m_table->rowCount(); ++row) {
        if (m_table->item(row, kLoginColumn)->data(Qt::UserRole).toLongLong() == userId) {
            m_table->selectRow(row);
            return true;
        }
    }
    return false;
}

qint64 UsersPage::selectedUserId() const {
    const QList<QTableWidgetItem*> items = m_table->selectedItems();
    if (items.isEmpty()) return 0;
    return m_table->item(items.first()->row(), kLoginColumn)->data(Qt::UserRole).toLongLong();
}

std::optional<User> UsersPage::selectedUser() const {
    const qint64 id = selectedUserId();
    for (const User& user : m_users) {
        if (user.id == id) return user;
    }
    return std::nullopt;
}

void UsersPage::onSelectionChanged() {
    const std::optional<User> user = selectedUser();
    m_selectedBox->setEnabled(user.has_value());
    if (user) {
        const int index = m_newRole->findData(static_cast<int>(user->role));
        if (index >= 0) m_newRole->setCurrentIndex(index);
    }
    m_activeButton->setText(user && !user->active ? tr("Acti&vate") : tr("&Deactivate"));
    m_activeButton->setAccessibleName(m_activeButton->text().remove(QLatin1Char('&')));
}

bool UsersPage::addUser() {
    if (!m_context.records() || !m_context.user()) {
        setMessage(tr("Log in as an administrator to add users."), true);
        return false;
    }
    if (m_password->text() != m_repeat->text()) {
        setMessage(tr("Password and Password again differ: type the same password twice."), true);
        return false;
    }
    try {
        const User created = m_context.records()->createUser(
            *m_context.user(), m_login->text().trimmed(), m_fullName->text().trimmed(),
            static_cast<Role>(m_role->currentData().toInt()), m_password->text());
        m_login->clear();
        m_fullName->clear();
        m_password->clear();
        m_repeat->clear();
        reload();
        selectUser(created.id);
        setMessage(tr("User %1 added.").arg(created.login), false);
        return true;
    } catch (const RecordsError& error) {
        setMessage(error.message(), true);
        return false;
    }
}

bool UsersPage::changeRole() {
    const std::optional<User> user = selectedUser();
    if (!user || !m_context.records() || !m_context.user()) return false;
    const Role role = static_cast<Role>(m_newRole->currentData().toInt());
    try {
        m_context.records()->setUserRole(*m_context.user(), user->id, role);
    } catch (const RecordsError& error) {
        setMessage(error.message(), true);
        onSelectionChanged();  // the list beside shows the role the user still has
        return false;
    }
    reload();
    setMessage(tr("%1 is now: %2.").arg(user->login, roleLabel(role)), false);
    return true;
}

bool UsersPage::toggleActive() {
    const std::optional<User> user = selectedUser();
    if (!user || !m_context.records() || !m_context.user()) return false;
    try {
        m_context.records()->setUserActive(*m_context.user(), user->id, !user->active);
    } catch (const RecordsError& error) {
        setMessage(error.message(), true);
        return false;
    }
    reload();
    setMessage(user->active ? tr("%1 deactivated: they can no longer log in.").arg(user->login)
                            : tr("%1 activated.").arg(user->login),
               false);
    return true;
}

bool UsersPage::resetPassword() {
    const std::optional<User> user = selectedUser();
    if (!user || !m_context.records() || !m_context.user()) return false;
    if (m_resetPassword->text() != m_resetRepeat->text()) {
        setMessage(tr("New password and Repeat differ: type the same password twice."), true);
        return false;
    }
    try {
        m_context.records()->setPassword(*m_context.user(), user->id, m_resetPassword->text());
    } catch (const RecordsError& error) {
        setMessage(error.message(), true);
        return false;
    }
    m_resetPassword->clear();
    m_resetRepeat->clear();
    setMessage(tr("Password of %1 reset.").arg(user->login), false);
    return true;
}

}  // namespace softcpm
