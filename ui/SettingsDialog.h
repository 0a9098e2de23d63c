#pragma once
/// @file SettingsDialog.h
/// The program's settings, kept in QSettings:
///   ui/language                    the interface language (switches at once; LanguageManager)
///   records/location               the records database: an SQLite file ("sqlite:PATH") or a
///                                  PostgreSQL server ("postgresql://USER:PASS@HOST:PORT/DB",
///                                  user and password percent-encoded); used at the next start
///   security/auto_logoff_minutes   automatic logoff after this much inactivity, 0..240 (0: never)
///   device/spec                    engineers only: "sim", "modbus://HOST:PORT" or
///                                  "comedi:/dev/comediN"; applied at once when no session
///                                  runs (RigFactory::setDeviceSpec), else at the next start
///   device/config_path             engineers only: the device config file (calibration);
///                                  used at the next start
/// OK validates every field (the message names the field and the allowed range) and stores
/// nothing unless all are valid.

#include <QDialog>
#include <QString>

class QComboBox;
class QDialogButtonBox;
class QEvent;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace softcpm {

class AppContext;
class LanguageManager;

/// GUI thread only.
class SettingsDialog final : public QDialog {
    Q_OBJECT

public:
    static constexpr const char* kLocationKey = "records/location";
    static constexpr const char* kAutoLogoffKey = "security/auto_logoff_minutes";
    static constexpr const char* kDeviceSpecKey = "device/spec";
    static constexpr const char* kDeviceConfigKey = "device/config_path";
    static constexpr int kMaxAutoLogoffMinutes = 240;
    static constexpr int kDefaultAutoLogoffMinutes = 15;

    SettingsDialog(AppContext& context, LanguageManager& languages, QWidget* parent = nullptr);

    /// Empty when @p spec is a device DeviceSpec parses ("sim", "modbus://HOST:PORT" with an
    /// IPv6 host in brackets allowed, port 1..65535, "comedi:/dev/comediN"), else the reason
    /// (naming the field and the allowed forms). Any thread.
    static QString checkDeviceSpec(const QString& spec);

    /// Validates and stores every field; false (the reason shown) when a field is invalid or
    /// the device could not be switched.
    bool apply();
    /// The message under the fields (empty when none).
    QString errorText() const;
    /// What apply() did beyond storing (e.g. "device switched", "applies at the next start").
    QString appliedText() const { return m_applied; }
    /// The device group is shown to engineers and administrators only.
    bool deviceSettingsVisible() const;

public slots:
    void accept() override;

protected:
    void changeEvent(QEvent* event) override;

private:
    void buildUi();
    void retranslateUi();
    void loadValues();
    void updateDatabaseFields();
    void showError(const QString& message);
    /// The location text of the database fields; empty with @p error set when invalid.
    QString locationText(QString* error) const;

    AppContext& m_context;
    LanguageManager& m_languages;
    QString m_applied;

    QGroupBox* m_languageBox = nullptr;
    QLabel* m_languageLabel = nullptr;
    QComboBox* m_language = nullptr;

    QGroupBox* m_databaseBox = nullptr;
    QRadioButton* m_sqlite = nullptr;
    QRadioButton* m_postgres = nullptr;
    QLabel* m_sqlitePathLabel = nullptr;
    QLineEdit* m_sqlitePath = nullptr;
    QPushButton* m_sqliteBrowse = nullptr;
    QLabel* m_hostLabel = nullptr;
    QLineEdit* m_host = nullptr;
    QLabel* m_portLabel = nullptr;
    QSpinBox* m_port = nullptr;
    QLabel* m_databaseNameLabel = nullptr;
    QLineEdit* m_databaseName = nullptr;
    QLabel* m_userLabel = nullptr;
    QLineEdit* m_user = nullptr;
    QLabel* m_passwordNote = nullptr;  ///< where the password comes from (never stored here)
    QLabel* m_databaseNote = nullptr;

    QGroupBox* m_securityBox = nullptr;
    QLabel* m_autoLogoffLabel = nullptr;
    QSpinBox* m_autoLogoff = nullptr;

    QGroupBox* m_deviceBox = nullptr;
    QLabel* m_deviceSpecLabel = nullptr;
    QLineEdit* m_deviceSpec = nullptr;
    QLabel* m_deviceConfigLabel = nullptr;
    QLineEdit* m_deviceConfig = nullptr;
    QPushButton* m_deviceConfigBrowse = nullptr;
    QLabel* m_deviceNote = nullptr;

    QLabel* m_error = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
};

}  // namespace softcpm
