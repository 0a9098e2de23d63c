#include "ui/SettingsDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QUrl>
#include <QVBoxLayout>

#include "ui/AppContext.h"
#include "ui/LanguageManager.h"
#include "ui/SessionHost.h"
#include "ui/records/Database.h"
#include "ui/records/PrivateFiles.h"
#include "ui/session/DeviceSpec.h"

namespace softcpm {

namespace {

QHBoxLayout* withButton(QWidget* field, QPushButton* button) {
    auto* row = new QHBoxLayout;
    row->addWidget(field, 1);
    row->addWidget(button);
    return row;
}

}  // namespace

SettingsDialog::SettingsDialog(AppContext& context, LanguageManager& languages, QWidget* parent)
    : QDialog(parent), m_context(context), m_languages(languages) {
    setObjectName(QStringLiteral("settingsDialog"));
    buildUi();
    retranslateUi();
    loadValues();
}

void SettingsDialog::buildUi() {
    auto* layout = new QVBoxLayout(this);

    m_languageBox = new QGroupBox(this);
    auto* languageForm = new QFormLayout(m_languageBox);
    m_languageLabel = new QLabel(m_languageBox);
    m_language = new QComboBox(m_languageBox);
    m_language->setObjectName(QStringLiteral("language"));
    for (const QString& code : LanguageManager::languages()) {
        m_language->addItem(LanguageManager::nativeName(code), code);
    }
    m_languageLabel->setBuddy(m_language);
    languageForm->addRow(m_languageLabel, m_language);
    layout->addWidget(m_languageBox);

    m_databaseBox = new QGroupBox(this);
    auto* databaseForm = new QFormLayout(m_databaseBox);
    m_sqlite = new QRadioButton(m_databaseBox);
    m_sqlite->setObjectName(QStringLiteral("databaseSqlite"));
    m_postgres = new QRadioButton(m_databaseBox);
    m_postgres->setObjectName(QStringLiteral("databasePostgres"));
    auto* kindRow = new QHBoxLayout;
    kindRow->addWidget(m_sqlite);
    kindRow->addWidget(m_postgres);
    kindRow->addStretch(1);
    databaseForm->addRow(kindRow);
    m_sqlitePathLabel = new QLabel(m_databaseBox);
    m_sqlitePath = new QLineEdit(m_databaseBox);
    m_sqlitePath->setObjectName(QStringLiteral("sqlitePath"));
    m_sqliteBrowse = new QPushButton(m_databaseBox);
    m_sqlitePathLabel->setBuddy(m_sqlitePath);
    databaseForm->addRow(m_sqlitePathLabel, withButton(m_sqlitePath, m_sqliteBrowse));
    m_hostLabel = new QLabel(m_databaseBox);
    m_host = new QLineEdit(m_databaseBox);
    m_host->setObjectName(QStringLiteral("postgresHost"));
    m_portLabel = new QLabel(m_databaseBox);
    m_port = new QSpinBox(m_databaseBox);
    m_port->setObjectName(QStringLiteral("postgresPort"));
    m_port->setRange(1, 65535);
    m_port->setValue(5432);
    m_databaseNameLabel = new QLabel(m_databaseBox);
    m_databaseName = new QLineEdit(m_databaseBox);
    m_databaseName->setObjectName(QStringLiteral("postgresDatabase"));
    m_userLabel = new QLabel(m_databaseBox);
    m_user = new QLineEdit(m_databaseBox);
    m_user->setObjectName(QStringLiteral("postgresUser"));
    const std::pair<QLabel*, QWidget*> rows[] = {{m_hostLabel, m_host},
                                                 {m_portLabel, m_port},
                                                 {m_databaseNameLabel, m_databaseName},
                                                 {m_userLabel, m_user}};
    for (const auto& [label, field] : rows) {
        label->setBuddy(field);
        databaseForm->addRow(label, field);
    }
    // No password field: a password in the settings file would be readable from the disk.
    m_passwordNote = new QLabel(m_databaseBox);
    m_passwordNote->setObjectName(QStringLiteral("postgresPasswordNote"));
    m_passwordNote->setWordWrap(true);
    databaseForm->addRow(m_passwordNote);
    m_databaseNote = new QLabel(m_databaseBox);
    m_databaseNote->setWordWrap(true);
    databaseForm->addRow(m_databaseNote);
    layout->addWidget(m_databaseBox);

    m_securityBox = new QGroupBox(this);
    auto* securityForm = new QFormLayout(m_securityBox);
    m_autoLogoffLabel = new QLabel(m_securityBox);
    m_autoLogoff = new QSpinBox(m_securityBox);
    m_autoLogoff->setObjectName(QStringLiteral("autoLogoff"));
    m_autoLogoff->setRange(0, kMaxAutoLogoffMinutes);
    m_autoLogoffLabel->setBuddy(m_autoLogoff);
    securityForm->addRow(m_autoLogoffLabel, m_autoLogoff);
    layout->addWidget(m_securityBox);

    m_deviceBox = new QGroupBox(this);
    m_deviceBox->setObjectName(QStringLiteral("deviceSettings"));
    auto* deviceForm = new QFormLayout(m_deviceBox);
    m_deviceSpecLabel = new QLabel(m_deviceBox);
    m_deviceSpec = new QLineEdit(m_deviceBox);
    m_deviceSpec->setObjectName(QStringLiteral("deviceSpec"));
    m_deviceSpecLabel->setBuddy(m_deviceSpec);
    deviceForm->addRow(m_deviceSpecLabel, m_deviceSpec);
    m_deviceConfigLabel = new QLabel(m_deviceBox);
    m_deviceConfig = new QLineEdit(m_deviceBox);
    m_deviceConfig->setObjectName(QStringLiteral("deviceConfigPath"));
    m_deviceConfigBrowse = new QPushButton(m_deviceBox);
    m_deviceConfigLabel->setBuddy(m_deviceConfig);
    deviceForm->addRow(m_deviceConfigLabel, withButton(m_deviceConfig, m_deviceConfigBrowse));
    m_deviceNote = new QLabel(m_deviceBox);
    m_deviceNote->setWordWrap(true);
    deviceForm->addRow(m_deviceNote);
    layout->addWidget(m_deviceBox);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("settingsError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    m_error->hide();
    layout->addWidget(m_error);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(m_buttons);

    connect(m_language, &QComboBox::currentIndexChanged, this, [this](int index) {
        const QString code = m_language->itemData(index).toString();
        if (code != m_languages.language() && !m_languages.setLanguage(code)) {
            showError(tr("Language: the translation for %1 is missing.")
                          .arg(LanguageManager::nativeName(code)));
        }
    });
    connect(m_sqlite, &QRadioButton::toggled, this, &SettingsDialog::updateDatabaseFields);
    connect(m_sqliteBrowse, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Records database file"), m_sqlitePath->text(),
                                         tr("SQLite databases (*.sqlite *.db);;All files (*)"),
                                         nullptr, QFileDialog::DontConfirmOverwrite);
        if (!path.isEmpty()) m_sqlitePath->setText(QDir::toNativeSeparators(path));
    });
    connect(m_deviceConfigBrowse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Device config file"), m_deviceConfig->text(),
            tr("JSON files (*.json);;All files (*)"), nullptr, QFileDialog::DontConfirmOverwrite);
        if (!path.isEmpty()) m_deviceConfig->setText(QDir::toNativeSeparators(path));
    });
    connect(m_buttons, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &SettingsDialog::reject);
}

void SettingsDialog::retranslateUi() {
    setWindowTitle(tr("Settings"));
    m_languageBox->setTitle(tr("Language"));
    m_languageLabel->setText(tr("&Language:"));
    m_language->setAccessibleName(tr("Interface language"));
    m_language->setToolTip(tr("Switches at once and is remembered"));

    m_databaseBox->setTitle(tr("Records database"));
    m_sqlite->setText(tr("&SQLite file on this computer"));
    m_sqlite->setAccessibleName(tr("SQLite file on this computer"));
    m_postgres->setText(tr("&PostgreSQL server (shared by several stations)"));
    m_postgres->setAccessibleName(tr("PostgreSQL server"));
    m_sqlitePathLabel->setText(tr("&File:"));
    m_sqlitePath->setAccessibleName(tr("SQLite database file"));
    m_sqliteBrowse->setText(tr("&Browse…"));
    m_sqliteBrowse->setAccessibleName(tr("Choose the SQLite database file"));
    m_hostLabel->setText(tr("&Host:"));
    m_host->setAccessibleName(tr("PostgreSQL host"));
    m_portLabel->setText(tr("P&ort:"));
    m_port->setAccessibleName(tr("PostgreSQL port"));
    m_port->setToolTip(tr("1 to 65535 (PostgreSQL's default: 5432)"));
    m_databaseNameLabel->setText(tr("&Database:"));
    m_databaseName->setAccessibleName(tr("PostgreSQL database name"));
    m_userLabel->setText(tr("&User:"));
    m_user->setAccessibleName(tr("PostgreSQL user"));
    m_passwordNote->setText(
        tr("The password is not stored here: PostgreSQL takes it from the environment "
           "variable PGPASSWORD or from the file ~/.pgpass (readable only by you, chmod 600; "
           "one line HOST:PORT:DATABASE:USER:PASSWORD)."));
    m_databaseNote->setText(
        tr("A change of the database takes effect at the next start of SoftCPM."));

    m_securityBox->setTitle(tr("Security"));
    m_autoLogoffLabel->setText(tr("Automatic logoff &after:"));
    m_autoLogoff->setSuffix(tr(" min"));
    m_autoLogoff->setSpecialValueText(tr("never"));
    m_autoLogoff->setAccessibleName(tr("Automatic logoff after minutes of inactivity"));
    m_autoLogoff->setToolTip(
        tr("0 to %1 minutes without input; 0: never").arg(kMaxAutoLogoffMinutes));

    m_deviceBox->setTitle(tr("Device (engineers)"));
    m_deviceSpecLabel->setText(tr("D&evice:"));
    m_deviceSpec->setAccessibleName(tr("Device"));
    m_deviceSpec->setPlaceholderText(tr("sim, modbus://HOST:PORT or comedi:/dev/comediN"));
    m_deviceSpec->setToolTip(m_deviceSpec->placeholderText());
    m_deviceConfigLabel->setText(tr("&Config file:"));
    m_deviceConfig->setAccessibleName(tr("Device config file"));
    m_deviceConfig->setPlaceholderText(tr("default"));
    m_deviceConfigBrowse->setText(tr("B&rowse…"));
    m_deviceConfigBrowse->setAccessibleName(tr("Choose the device config file"));
    m_deviceNote->setText(
        tr("A new device is used at once when no session runs, otherwise at "
           "the next start. A new config file is used at the next start."));
}

void SettingsDialog::changeEvent(QEvent* event) {
    QDialog::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) retranslateUi();
}

void SettingsDialog::loadValues() {
    QSettings& settings = m_context.settings();
    {
        const QSignalBlocker blocker(m_language);
        const int index = m_language->findData(m_languages.language());
        m_language->setCurrentIndex(index >= 0 ? index : 0);
    }

    DatabaseLocation location = DatabaseLocation::defaultLocation();
    const QString stored = settings.value(QLatin1String(kLocationKey)).toString();
    if (!stored.isEmpty()) {
        try {
            location = DatabaseLocation::parse(stored);
        } catch (const RecordsError& error) {
            showError(tr("The stored database location is invalid: %1").arg(error.message()));
        }
    }
    m_sqlite->setChecked(location.kind == DatabaseLocation::Kind::Sqlite);
    m_postgres->setChecked(location.kind == DatabaseLocation::Kind::Postgres);
    m_sqlitePath->setText(
        QDir::toNativeSeparators(location.kind == DatabaseLocation::Kind::Sqlite
                                     ? location.sqlitePath
                                     : DatabaseLocation::defaultLocation().sqlitePath));
    if (location.kind == DatabaseLocation::Kind::Postgres) {
        m_host->setText(location.host);
        m_port->setValue(location.port);
        m_databaseName->setText(location.databaseName);
        m_user->setText(location.user);
    }
    updateDatabaseFields();

    m_autoLogoff->setValue(
        settings.value(QLatin1String(kAutoLogoffKey), kDefaultAutoLogoffMinutes).toInt());

    m_deviceSpec->setText(
        settings.value(QLatin1String(kDeviceSpecKey), m_context.factory().deviceSpec()).toString());
    m_deviceConfig->setText(settings.value(QLatin1String(kDeviceConfigKey)).toString());
    m_deviceBox->setVisible(m_context.can(Role::Engineer));
}

void SettingsDialog::updateDatabaseFields() {
    const bool sqlite = m_sqlite->isChecked();
    for (QWidget* widget :
         {static_cast<QWidget*>(m_sqlitePath), static_cast<QWidget*>(m_sqliteBrowse),
          static_cast<QWidget*>(m_sqlitePathLabel)}) {
        widget->setEnabled(sqlite);
    }
    for (QWidget* widget :
         {static_cast<QWidget*>(m_host), static_cast<QWidget*>(m_port),
          static_cast<QWidget*>(m_databaseName), static_cast<QWidget*>(m_user),
          static_cast<QWidget*>(m_passwordNote), static_cast<QWidget*>(m_hostLabel),
          static_cast<QWidget*>(m_portLabel), static_cast<QWidget*>(m_databaseNameLabel),
          static_cast<QWidget*>(m_userLabel)}) {
        widget->setEnabled(!sqlite);
    }
}

bool SettingsDialog::deviceSettingsVisible() const { return !m_deviceBox->isHidden(); }

QString SettingsDialog::errorText() const {
    return m_error->isHidden() ? QString() : m_error->text();
}

void SettingsDialog::showError(const QString& message) {
    m_error->setText(message);
    m_error->setVisible(!message.isEmpty());
}

QString SettingsDialog::checkDeviceSpec(const QString& spec) {
    QString error;
    DeviceSpec::parse(spec, &error);  // the one parser, as softcpm-cli's and the factory's
    return error;
}

QString SettingsDialog::locationText(QString* error) const {
    QString text;
    if (m_sqlite->isChecked()) {
        const QString path = QDir::fromNativeSeparators(m_sqlitePath->text().trimmed());
        if (path.isEmpty()) {
            *error = tr("Database file: give the path of the SQLite file.");
            return {};
        }
        text = QStringLiteral("sqlite:") + path;
    } else {
        if (m_host->text().trimmed().isEmpty()) {
            *error = tr("Host: give the PostgreSQL server's host name or address.");
            return {};
        }
        if (m_databaseName->text().trimmed().isEmpty()) {
            *error = tr("Database: give the name of the PostgreSQL database.");
            return {};
        }
        if (m_user->text().trimmed().isEmpty()) {
            *error = tr("User: give the PostgreSQL user name.");
            return {};
        }
        const auto encode = [](const QString& value) {
            return QString::fromLatin1(QUrl::toPercentEncoding(value));
        };
        // Concatenated, not arg(): the encoded values contain "%40"-style markers.
        text = QStringLiteral("postgresql://") + encode(m_user->text().trimmed()) +
               QLatin1Char('@') + m_host->text().trimmed() + QLatin1Char(':') +
               QString::number(m_port->value()) + QLatin1Char('/') +
               encode(m_databaseName->text().trimmed());
    }
    try {
        DatabaseLocation::parse(text);
    } catch (const RecordsError& e) {
        *error = e.message();
        return {};
    }
    return text;
}

bool SettingsDialog::apply() {
    showError(QString());
    m_applied.clear();
    QString error;
    const QString location = locationText(&error);
    if (location.isEmpty()) {
        showError(error);
        return false;
    }
    const int autoLogoff = m_autoLogoff->value();
    if (autoLogoff < 0 || autoLogoff > kMaxAutoLogoffMinutes) {  // the spin box clamps already
        showError(tr("Automatic logoff: %1 min is outside 0 to %2 min.")
                      .arg(autoLogoff)
                      .arg(kMaxAutoLogoffMinutes));
        return false;
    }
    const bool engineer = m_context.can(Role::Engineer);
    const QString spec = m_deviceSpec->text().trimmed();
    if (engineer) {
        const QString problem = checkDeviceSpec(spec);
        if (!problem.isEmpty()) {
            showError(problem);
            m_deviceSpec->setFocus();
            return false;
        }
    }

    // Everything is valid: switch the device first (it may still refuse), then store.
    QStringList applied;
    if (engineer && spec != m_context.factory().deviceSpec()) {
        const HostPhase phase = m_context.session().phase();
        if (phase == HostPhase::Idle || phase == HostPhase::Ended) {
            const QString refused = m_context.factory().setDeviceSpec(spec);
            if (!refused.isEmpty()) {
                showError(tr("Device: %1").arg(refused));
                return false;
            }
            applied << tr("Device switched to %1.").arg(m_context.factory().deviceName());
        } else {
            applied << tr("The device %1 is used at the next start (a session runs).").arg(spec);
        }
    }
    QSettings& settings = m_context.settings();
    const QString oldLocation =
        settings
            .value(QLatin1String(kLocationKey),
                   QStringLiteral("sqlite:") + DatabaseLocation::defaultLocation().sqlitePath)
            .toString();
    settings.setValue(QLatin1String(kLocationKey), location);
    settings.setValue(QLatin1String(kAutoLogoffKey), autoLogoff);
    if (engineer) {
        settings.setValue(QLatin1String(kDeviceSpecKey), spec);
        settings.setValue(QLatin1String(kDeviceConfigKey),
                          QDir::fromNativeSeparators(m_deviceConfig->text().trimmed()));
    }
    settings.sync();
    makeSettingsFileOwnerOnly(settings);
    if (settings.status() != QSettings::NoError) {
        showError(tr("The settings could not be saved (%1).").arg(settings.fileName()));
        return false;
    }
    if (location != oldLocation) {
        applied << tr("The records database changes at the next start.");
    }
    m_applied = applied.join(QLatin1Char(' '));
    return true;
}

void SettingsDialog::accept() {
    if (apply()) QDialog::accept();
}

}  // namespace softcpm
