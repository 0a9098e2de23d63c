#pragma once
/// @file TunableController.h
/// Shared plumbing for controllers whose parameters live in one struct described by a
/// ParameterTable: the by-name access of the Controller interface, written once.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/Controller.h"
#include "core/ParameterTable.h"

namespace softcpm {

template <class Params>
class TunableController : public Controller {
public:
    const std::vector<ParameterSpec>& parameterSpecs() const override { return m_table.specs(); }
    std::string setParameter(std::string_view name, double value) override {
        return m_table.set(m_params, name, value);
    }
    double parameter(std::string_view name) const override { return m_table.get(m_params, name); }
    double liveParameter(std::size_t index) const noexcept override {
        return m_table.getByIndex(m_params, index);
    }
    void applyLiveParameter(std::size_t index, double value) noexcept override {
        m_table.setByIndex(m_params, index, value);
    }

    /// The typed parameter struct. Off the loop.
    const Params& params() const noexcept { return m_params; }
    /// Replaces every parameter; takes effect at the next configure(). Off the loop.
    void setParams(const Params& params) noexcept { m_params = params; }

protected:
    explicit TunableController(const ParameterTable<Params>& table)
        : m_table(table), m_params(table.defaults()) {}

    /// What every configure() checks first: the parameters against their table and the
    /// context's sample period and output limits. Throws std::invalid_argument whose message
    /// starts with @p kind ("PID: ..."). Off the loop.
    void checkConfiguration(const ControllerContext& context, std::string_view kind) const {
        if (const std::string error = m_table.validate(m_params); !error.empty()) {
            throw std::invalid_argument(std::string(kind) + ": " + error);
        }
        if (!(context.samplePeriodS > 0.0) || !(context.outputMaxBar > context.outputMinBar)) {
            throw std::invalid_argument(std::string(kind) +
                                        ": sample period must be > 0 and output limits ordered");
        }
    }

    const ParameterTable<Params>& m_table;
    Params m_params;
};

}  // namespace softcpm
