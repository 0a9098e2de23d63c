#include "devices/DeviceHandle.h"

#include <utility>

namespace softcpm {

DeviceHandle::DeviceHandle(std::unique_ptr<JointDevice> device)
    : m_device(std::move(device)), m_engineSide(*m_device) {}

DeviceHandle::~DeviceHandle() { cleanup(); }

bool DeviceHandle::advancesPerWrite() noexcept {
    const SimulationHooks* hooks = m_device->simulationHooks();
    return hooks != nullptr && hooks->advancesPerWrite();
}

bool DeviceHandle::fail(std::string reason, std::string* error) {
    if (error != nullptr) {
        *error = reason;
    }
    return false;
}

bool DeviceHandle::configure(std::string* error) {
    if (m_lifecycle != DeviceLifecycle::Unconfigured) {
        return fail(m_device->name() + ": configure needs an unconfigured device (clean up first)",
                    error);
    }
    std::string why;
    if (!m_device->configure(&why)) {
        m_lifecycle = DeviceLifecycle::Error;
        m_error = why;
        return fail(why, error);
    }
    m_lifecycle = DeviceLifecycle::Configured;
    m_error.clear();
    return true;
}

bool DeviceHandle::activate(std::string* error) {
    if (m_lifecycle != DeviceLifecycle::Configured) {
        return fail(m_device->name() + ": activate needs a configured, inactive device", error);
    }
    std::string why;
    if (!m_device->activate(&why)) {
        m_lifecycle = DeviceLifecycle::Error;
        m_error = why;
        return fail(why, error);
    }
    m_lifecycle = DeviceLifecycle::Active;
    return true;
}

void DeviceHandle::deactivate() noexcept {
    if (m_lifecycle == DeviceLifecycle::Active) {
        m_device->deactivate();
        m_lifecycle = DeviceLifecycle::Configured;
    }
}

void DeviceHandle::cleanup() noexcept {
    deactivate();
    if (m_lifecycle != DeviceLifecycle::Unconfigured) {
        m_device->cleanup();
        m_lifecycle = DeviceLifecycle::Unconfigured;
    }
}

}  // namespace softcpm
