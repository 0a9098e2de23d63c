#pragma once
/// @file AppContext.h
/// What every page of the main window shares: the records, the logged-in user, the session
/// host, the rig factory, the gains chosen for the next session and the settings. Pages take
/// an AppContext& and listen to its signals; they never own each other.
///
/// GUI thread only.

#include <QJsonObject>
#include <QObject>
#include <QSettings>
#include <QString>
#include <map>
#include <memory>
#include <optional>

#include "core/Identification.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/records/RecordTypes.h"
#include "ui/session/RigFactory.h"

namespace softcpm {

class SessionHost;

class AppContext final : public QObject {
    Q_OBJECT

public:
    /// Takes the open database (nullptr: no records, e.g. a test of a page alone) and the
    /// factory; creates the SessionHost with @p lockStep for tests and screenshots.
    AppContext(std::unique_ptr<Database> database, std::unique_ptr<RigFactory> factory,
               bool lockStep = false, QObject* parent = nullptr);
    ~AppContext() override;

    Database* database() { return m_database.get(); }
    RecordStore* records() { return m_records.get(); }
    RigFactory& factory() { return *m_factory; }
    SessionHost& session() { return *m_session; }
    QSettings& settings() { return m_settings; }

    /// The logged-in user; nullopt when logged off.
    const std::optional<User>& user() const { return m_user; }
    void setUser(std::optional<User> user);
    /// True when a user is logged in with at least @p role.
    bool can(Role role) const;

    /// Controller and gains the next session uses (the tuning panel sets them).
    QString controllerKind() const { return m_controllerKind; }
    void setControllerKind(const QString& kind);
    /// Parameters that differ from the defaults, for @p kind, {"sigma": 80, ...}.
    QJsonObject nextSessionGains(const QString& kind) const;
    void setNextSessionGains(const QString& kind, const QJsonObject& gains,
                             const QString& gainSetName = QString());
    QString gainSetName(const QString& kind) const;

    /// The identified model that the tuning, the margin checks and the what-if use: the one
    /// stored for the machine (reloadIdentifiedModel) or one the engineer loaded from a file.
    const std::optional<IdentifiedModel>& identifiedModel() const { return m_model; }
    /// Where the model came from (a file path), or why there is none.
    QString identifiedModelSource() const { return m_modelSource; }
    void setIdentifiedModel(std::optional<IdentifiedModel> model, const QString& source);
    /// Reads the machine's stored model through the factory (after an identification or a
    /// change of device).
    void reloadIdentifiedModel();

    /// The patient chosen on the setup page (0: none).
    qint64 patientId() const { return m_patientId; }
    void setPatientId(qint64 id);

signals:
    void userChanged();
    void controllerChanged();
    void patientChanged();
    void identifiedModelChanged();

private:
    std::unique_ptr<Database> m_database;
    std::unique_ptr<RecordStore> m_records;
    std::unique_ptr<RigFactory> m_factory;
    std::unique_ptr<SessionHost> m_session;
    QSettings m_settings;
    std::optional<User> m_user;
    QString m_controllerKind = QStringLiteral("ASTFC");
    std::map<QString, QJsonObject> m_gains;
    std::map<QString, QString> m_gainSetNames;
    qint64 m_patientId = 0;
    std::optional<IdentifiedModel> m_model;
    QString m_modelSource;
};

}  // namespace softcpm
