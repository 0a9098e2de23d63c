#include "ui/LoginDialog.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QGuiApplication>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/records/RecordStore.h"

namespace softcpm {

namespace {

/// Shows the wait cursor while the slow password hash runs (a fraction of a second).
class WaitCursor {
public:
    WaitCursor() { QGuiApplication::setOverrideCursor(Qt::WaitCursor); }
    ~WaitCursor() { QGuiApplication::restoreOverrideCursor(); }
    WaitCursor(const WaitCursor&) = delete;
    WaitCursor& operator=(const WaitCursor&) = delete;
};

}  // namespace

LoginDialog::LoginDialog(RecordStore& store, QWidget* parent) : QDialog(parent), m_store(store) {
    setObjectName(QStringLiteral("loginDialog"));
    try {
        m_firstAdmin = !m_store.hasUsers();
    } catch (const std::exception&) {
        m_firstAdmin = false;  // the login then reports the database problem
    }
    buildUi();
    retranslateUi();
    m_waitTimer.setInterval(250);
    connect(&m_waitTimer, &QTimer::timeout, this, &LoginDialog::updateWait);
    // The wait belongs to one login; another one may try at once (the records enforce each).
    connect(m_login, &QLineEdit::textEdited, this, [this] {
        if (isWaiting()) {
            m_waitMs = 0;
            updateWait();
        }
    });
}

LoginDialog::~LoginDialog() = default;

void LoginDialog::buildUi() {
    auto* layout = new QVBoxLayout(this);
    m_intro = new QLabel(this);
    m_intro->setObjectName(QStringLiteral("loginIntro"));
    m_intro->setWordWrap(true);
    layout->addWidget(m_intro);

    m_form = new QFormLayout();
    m_login = new QLineEdit(this);
    m_login->setObjectName(QStringLiteral("loginEdit"));
    m_login->setMaxLength(64);
    m_fullName = new QLineEdit(this);
    m_fullName->setObjectName(QStringLiteral("fullNameEdit"));
    m_fullName->setMaxLength(200);
    m_password = new QLineEdit(this);
    m_password->setObjectName(QStringLiteral("passwordEdit"));
    m_password->setEchoMode(QLineEdit::Password);
    m_repeat = new QLineEdit(this);
    m_repeat->setObjectName(QStringLiteral("repeatPasswordEdit"));
    m_repeat->setEchoMode(QLineEdit::Password);
    m_loginLabel = new QLabel(this);
    m_fullNameLabel = new QLabel(this);
    m_passwordLabel = new QLabel(this);
    m_repeatLabel = new QLabel(this);
    m_loginLabel->setBuddy(m_login);
    m_fullNameLabel->setBuddy(m_fullName);
    m_passwordLabel->setBuddy(m_password);
    m_repeatLabel->setBuddy(m_repeat);
    m_form->addRow(m_loginLabel, m_login);
    if (m_firstAdmin) {
        m_form->addRow(m_fullNameLabel, m_fullName);
    } else {
        m_fullName->hide();
        m_fullNameLabel->hide();
    }
    m_form->addRow(m_passwordLabel, m_password);
    if (m_firstAdmin) {
        m_form->addRow(m_repeatLabel, m_repeat);
    } else {
        m_repeat->hide();
        m_repeatLabel->hide();
    }
    layout->addLayout(m_form);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("loginError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("QLabel { color: #B71C1C; font-weight: bold; }"));
    m_error->hide();
    layout->addWidget(m_error);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &LoginDialog::submit);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(m_buttons);

    setTabOrder(m_login, m_fullName);
    setTabOrder(m_fullName, m_password);
    setTabOrder(m_password, m_repeat);
    m_login->setFocus();
    setMinimumWidth(fontMetrics().horizontalAdvance(QLatin1Char('M')) * 32);
}

void LoginDialog::retranslateUi() {
    setWindowTitle(m_firstAdmin ? tr("SoftCPM — create the first administrator")
                                : tr("SoftCPM — log in"));
    m_intro->setText(m_firstAdmin
                         ? tr("This database has no users yet. Create the first administrator; "
                              "they can then add therapists and engineers.")
                         : tr("Log in with your user name and password."));
    m_loginLabel->setText(tr("&User name:"));
    m_fullNameLabel->setText(tr("&Full name:"));
    m_passwordLabel->setText(tr("&Password:"));
    m_repeatLabel->setText(tr("&Repeat password:"));
    m_login->setAccessibleName(tr("User name"));
    m_fullName->setAccessibleName(tr("Full name"));
    m_password->setAccessibleName(tr("Password"));
    m_repeat->setAccessibleName(tr("Repeat password"));
    m_password->setPlaceholderText(m_firstAdmin ? tr("at least 8 characters") : QString());
    m_buttons->button(QDialogButtonBox::Ok)
        ->setText(m_firstAdmin ? tr("&Create administrator") : tr("&Log in"));
    m_buttons->button(QDialogButtonBox::Cancel)->setText(tr("Cancel"));
}

void LoginDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QDialog::changeEvent(event);
}

QString LoginDialog::errorText() const { return m_error->text(); }

void LoginDialog::showError(const QString& text) {
    m_error->setText(text);
    m_error->setVisible(!text.isEmpty());
}

void LoginDialog::startWait(qint64 waitMs) {
    m_waitUntil.start();
    m_waitMs = waitMs;
    updateWait();
}

void LoginDialog::updateWait() {
    QPushButton* ok = m_buttons->button(QDialogButtonBox::Ok);
    const qint64 left = m_waitMs - m_waitUntil.elapsed();
    if (left <= 0) {
        m_waitTimer.stop();
        ok->setEnabled(true);
        retranslateUi();
        return;
    }
    ok->setEnabled(false);
    ok->setText(tr("Wait %1 s").arg((left + 999) / 1000));
    if (!m_waitTimer.isActive()) m_waitTimer.start();
}

bool LoginDialog::isWaiting() const { return m_waitTimer.isActive(); }

void LoginDialog::submit() {
    if (isWaiting()) return;
    const QString login = m_login->text().trimmed();
    if (login.isEmpty()) {
        showError(tr("User name: enter your user name."));
        m_login->setFocus();
        return;
    }
    if (m_firstAdmin) {
        if (m_fullName->text().trimmed().isEmpty()) {
            showError(tr("Full name: enter 1 to 200 characters."));
            m_fullName->setFocus();
            return;
        }
        if (m_password->text().size() < 8) {
            showError(tr("Password: at least 8 characters."));
            m_password->setFocus();
            return;
        }
        if (m_password->text() != m_repeat->text()) {
            showError(tr("Repeat password: the two passwords differ."));
            m_repeat->clear();
            m_repeat->setFocus();
            return;
        }
        try {
            const WaitCursor wait;
            m_user = m_store.createFirstAdministrator(login, m_fullName->text().trimmed(),
                                                      m_password->text());
        } catch (const std::exception& e) {
            showError(QString::fromStdString(e.what()));
            return;
        }
    } else {
        try {
            const WaitCursor wait;
            m_user = m_store.authenticate(login, m_password->text());
        } catch (const LoginThrottled& e) {
            // Not a sleep: the button waits out the delay while the window stays responsive.
            startWait(e.retryAfterMs());
            showError(e.message());
            return;
        } catch (const std::exception& e) {
            showError(QString::fromStdString(e.what()));
            return;
        }
        if (!m_user) {
            // The same answer for an unknown login, a wrong password and an inactive user.
            showError(tr("Wrong user name or password."));
            m_password->clear();
            m_password->setFocus();
            return;
        }
    }
    m_password->clear();
    m_repeat->clear();
    showError(QString());
    accept();
}

}  // namespace softcpm
