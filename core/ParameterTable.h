#pragma once
/// @file ParameterTable.h
/// Binds ParameterSpecs to the double members of a parameter struct, so a struct can be read,
/// validated and set by name (scenario files, the CLI, the tuning panel) without one
/// hand-written if-chain per struct.

#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/ParameterSpec.h"

namespace softcpm {

/// One row: the description of a parameter and the member that holds it.
template <class Params>
struct ParameterBinding {
    ParameterSpec spec;
    double Params::*member;
};

/// A list of bindings for one parameter struct. Off the loop only (strings, vectors).
template <class Params>
class ParameterTable {
public:
    explicit ParameterTable(std::vector<ParameterBinding<Params>> rows) : m_rows(std::move(rows)) {
        for (const auto& row : m_rows) {
            m_specs.push_back(row.spec);
        }
    }

    /// Every parameter's spec, in declaration order.
    const std::vector<ParameterSpec>& specs() const noexcept { return m_specs; }

    /// The struct holding every default value.
    Params defaults() const {
        Params p{};
        for (const auto& row : m_rows) {
            p.*row.member = row.spec.defaultValue;
        }
        return p;
    }

    /// Sets one value by name. Returns an empty string on success, else a message naming
    /// the parameter and the allowed range (the struct is left unchanged).
    std::string set(Params& p, std::string_view name, double value) const {
        for (const auto& row : m_rows) {
            if (row.spec.name == name) {
                std::string error = checkParameterValue(row.spec, value);
                if (error.empty()) {
                    p.*row.member = value;
                }
                return error;
            }
        }
        return "unknown parameter '" + std::string(name) + "'";
    }

    /// Sets the value of row @p index without checks (the caller validated it). Real-time safe.
    void setByIndex(Params& p, std::size_t index, double value) const noexcept {
        if (index < m_rows.size()) {
            p.*(m_rows[index].member) = value;
        }
    }

    /// The value of row @p index, NaN for an index out of range. Real-time safe.
    double getByIndex(const Params& p, std::size_t index) const noexcept {
        return index < m_rows.size() ? p.*(m_rows[index].member)
                                     : std::numeric_limits<double>::quiet_NaN();
    }

    /// Reads one value by name; throws std::out_of_range for an unknown name.
    double get(const Params& p, std::string_view name) const {
        for (const auto& row : m_rows) {
            if (row.spec.name == name) {
                return p.*row.member;
            }
        }
        throw std::out_of_range("unknown parameter '" + std::string(name) + "'");
    }

    /// Checks every member; empty string when all are in range, else the first problem.
    std::string validate(const Params& p) const {
        for (const auto& row : m_rows) {
            std::string error = checkParameterValue(row.spec, p.*row.member);
            if (!error.empty()) {
                return error;
            }
        }
        return {};
    }

private:
    std::vector<ParameterBinding<Params>> m_rows;
    std::vector<ParameterSpec> m_specs;
};

}  // namespace softcpm
