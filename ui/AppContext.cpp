#include "ui/AppContext.h"

#include <utility>

#include "ui/SessionHost.h"
#include "ui/records/PrivateFiles.h"

namespace softcpm {

AppContext::AppContext(std::unique_ptr<Database> database, std::unique_ptr<RigFactory> factory,
                       bool lockStep, QObject* parent)
    : QObject(parent), m_database(std::move(database)), m_factory(std::move(factory)) {
    makeSettingsFileOwnerOnly(m_settings);  // it names the records and the devices
    if (m_database) {
        m_records = std::make_unique<RecordStore>(*m_database);
    }
    SessionHostOptions options;
    options.lockStep = lockStep;
    m_session = std::make_unique<SessionHost>(*m_factory, options);
    if (m_database) {
        m_session->setRecords(m_records.get(), m_database->location());
    }
    QString problem;
    m_model = m_factory->identifiedModel(&problem);
    m_modelSource = m_model ? m_factory->calibrationPath() : problem;
}

void AppContext::setIdentifiedModel(std::optional<IdentifiedModel> model, const QString& source) {
    m_model = std::move(model);
    m_modelSource = source;
    emit identifiedModelChanged();
}

void AppContext::reloadIdentifiedModel() {
    QString problem;
    std::optional<IdentifiedModel> model = m_factory->identifiedModel(&problem);
    const bool found = model.has_value();
    setIdentifiedModel(std::move(model), found ? m_factory->calibrationPath() : problem);
}

AppContext::~AppContext() {
    // The host stops its session (and closes its record) before the records go away.
    m_session.reset();
}

void AppContext::setUser(std::optional<User> user) {
    const bool same = user.has_value() == m_user.has_value() &&
                      (!user || (user->id == m_user->id && user->role == m_user->role &&
                                 user->active == m_user->active));
    m_user = std::move(user);
    if (!same) {
        emit userChanged();
    }
}

bool AppContext::can(Role role) const {
    return m_user && m_user->active && static_cast<int>(m_user->role) >= static_cast<int>(role);
}

void AppContext::setControllerKind(const QString& kind) {
    if (kind == m_controllerKind) {
        return;
    }
    m_controllerKind = kind;
    emit controllerChanged();
}

QJsonObject AppContext::nextSessionGains(const QString& kind) const {
    const auto it = m_gains.find(kind);
    return it == m_gains.end() ? QJsonObject{} : it->second;
}

void AppContext::setNextSessionGains(const QString& kind, const QJsonObject& gains,
                                     const QString& gainSetName) {
    m_gains[kind] = gains;
    m_gainSetNames[kind] = gainSetName;
    emit controllerChanged();
}

QString AppContext::gainSetName(const QString& kind) const {
    const auto it = m_gainSetNames.find(kind);
    return it == m_gainSetNames.end() ? QString() : it->second;
}

void AppContext::setPatientId(qint64 id) {
    if (id == m_patientId) {
        return;
    }
    m_patientId = id;
    emit patientChanged();
}

}  // namespace softcpm
