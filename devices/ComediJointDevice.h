#pragma once
/// @file ComediJointDevice.h
/// The joint on a Comedi DAQ card (PCI or USB, Linux): three analog inputs (potentiometer,
/// two pressure transducers), two analog outputs (proportional pressure valves) and one digital
/// input (the patient's stop button), all through ComediApi so that it is tested with a fake.
/// Setup and wiring are in docs/comedi.md.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "devices/Calibration.h"
#include "devices/ComediApi.h"
#include "devices/JointDevice.h"

namespace softcpm {

/// Which card, which channels, which ranges, and how volts map to deg and bar. Plain data; the
/// field comments give the key of the device file (docs/comedi.md), which messages also use.
struct ComediDeviceConfig {
    static constexpr int kMaxSubdevice = 31;
    static constexpr int kMaxChannel = 255;
    static constexpr int kMaxRange = 63;
    /// comedi refuses a settling wait of 100 us or more; 50 us x 3 inputs stays well inside the
    /// 1 ms period.
    static constexpr int kMaxInputSettleNs = 50000;
    static constexpr double kMaxSafePressureBar = 10.0;

    std::string deviceFile = "/dev/comedi0";  ///< device
    int analogInputSubdevice = 0;             ///< analog_input_subdevice
    int analogOutputSubdevice = 1;            ///< analog_output_subdevice
    int digitalInputSubdevice = -1;           ///< digital_input_subdevice; -1 = no stop button
    int angleChannel = 0;                     ///< angle_channel (analog input)
    int pressureAChannel = 1;                 ///< pressure_a_channel (analog input)
    int pressureBChannel = 2;                 ///< pressure_b_channel (analog input)
    int valveAChannel = 0;                    ///< valve_a_channel (analog output)
    int valveBChannel = 1;                    ///< valve_b_channel (analog output)
    int stopButtonChannel = 0;                ///< stop_button_channel (digital input)
    int inputRange = 0;                       ///< input_range: index into the card's AI ranges
    int outputRange = 0;                      ///< output_range: index into the card's AO ranges
    ComediAref aref = ComediAref::Ground;     ///< aref of the analog inputs (outputs: ground)
    /// stop_button_active_level "high"/"low". Low by default: a normally-closed button pulling
    /// the input high reads as pressed when it is pressed *or* when its wire breaks.
    bool stopButtonActiveHigh = false;
    /// safe_pressure_bar: both valves at activate(), deactivate() and on a non-finite command.
    /// The nominal p0, not 0: venting both muscles drops the limb.
    double safePressureBar = 2.94;
    int inputSettleNs = 0;  ///< input_settle_ns: multiplexer settling before each conversion
    /// heartbeat_subdevice: digital-output or DIO subdevice of the watchdog heartbeat line,
    /// toggled on every write() while the session is healthy (docs/comedi.md); -1 = none.
    int heartbeatSubdevice = -1;
    int heartbeatChannel = 0;      ///< heartbeat_channel
    JointCalibration calibration;  ///< calibration: volts <-> deg / bar

    friend bool operator==(const ComediDeviceConfig&, const ComediDeviceConfig&) = default;
};

/// The analog inputs, for the calibration wizard.
enum class ComediInput { Angle = 0, PressureA = 1, PressureB = 2 };
/// The analog outputs, for the calibration wizard.
enum class ComediOutput { ValveA = 0, ValveB = 1 };

/// Joint on a Comedi card. Lifecycle as JointDevice; read()/write() on the control thread only,
/// everything else off the loop, never concurrently with read()/write() (ComediApi is not
/// thread-safe) unless stated otherwise.
class ComediJointDevice final : public JointDevice {
public:
    /// @param api LibComediApi in the application, a fake in tests. Must not be null.
    ComediJointDevice(ComediDeviceConfig config, std::unique_ptr<ComediApi> api);
    /// Deactivates if still active, so the valves are left at the safe pressure.
    ~ComediJointDevice() override;
    ComediJointDevice(const ComediJointDevice&) = delete;
    ComediJointDevice& operator=(const ComediJointDevice&) = delete;

    /// "COMEDI /dev/comedi0". Any thread.
    std::string name() const override;
    bool isSimulation() const noexcept override { return false; }
    /// Validates the configuration (validate()); opens nothing. Off the loop.
    bool configure(std::string* error) override;
    /// Opens the card, checks that every subdevice, channel, range and reference exists, sets
    /// the stop-button channel to input, writes the safe pressure to both valves and reads
    /// every input once. On failure the card is closed again. Off the loop.
    bool activate(std::string* error) override;
    /// counts -> volts -> deg/bar through the calibration, and the stop button. The
    /// conversions come from the previous write()'s instruction list (taken right after the
    /// valve outputs, one call per tick); without one (the first tick, after a failed write) a
    /// list of the inputs alone. False (and @p reading untouched) on any read error or when not
    /// active. Control thread.
    bool read(JointReading& reading) noexcept override;
    /// bar -> volts through the valve calibration, clamped to the output range, -> counts, in
    /// one comedi_do_insnlist with the heartbeat toggle and the next tick's input conversions.
    /// A non-finite command writes the safe pressure instead and returns false. False on any
    /// error (the list stops at the first failed instruction, as the kernel does). Control
    /// thread.
    bool write(const JointCommand& command) noexcept override;
    /// Writes the safe pressure to both valves, drops the heartbeat line to 0 and closes the
    /// card. Off the loop.
    void deactivate() noexcept override;
    /// false stops the heartbeat (the line keeps its level, so the external watchdog relay
    /// drops out); true toggles it again from the next write(). Control thread.
    void setHealthy(bool healthy) noexcept override { m_healthy = healthy; }
    /// The volts of the three inputs, one conversion each (no calibration). False on a read
    /// error or when not active. Control thread, or off the loop with the loop stopped.
    bool readRaw(JointRawReading& raw) noexcept override;
    /// DeviceComediError with comedi's message (and errno as code) after a failed read() or
    /// write() call to the card; None after a refused non-finite command or before any
    /// failure. Control thread; no allocation.
    FaultKind lastFailure(FaultDetail& detail) const noexcept override;

    /// Empty when @p config is usable, else what is wrong, naming the file key and the allowed
    /// range ("angle_channel 300 is out of range (0..255)"). Any thread.
    static std::string validate(const ComediDeviceConfig& config);

    /// The configuration given at construction. Any thread.
    const ComediDeviceConfig& config() const noexcept { return m_config; }
    /// Board and driver reported by the card after activate(), else empty. Off the loop.
    const std::string& boardName() const noexcept { return m_boardName; }
    bool isActive() const noexcept { return m_active; }

    /// Raw volts of one input for a calibration point, the mean of @p samples readings (noise
    /// averages out). Requires activate(); false with a reason on error. Off the loop, with
    /// the control loop stopped.
    bool readChannelVolts(ComediInput input, double& volts, int samples = 1,
                          std::string* error = nullptr);
    /// Puts a raw voltage on one valve (clamped to the output range), to calibrate it against
    /// the pressure transducer. Requires activate(). Off the loop, with the control loop
    /// stopped.
    bool writeOutputVolts(ComediOutput output, double volts, std::string* error = nullptr);
    /// The raw volts of an input at the last successful read() (NaN before), so a wizard can
    /// show live values while the loop runs. Any thread.
    double lastVolts(ComediInput input) const noexcept {
        return m_lastVolts[static_cast<std::size_t>(input)].load(std::memory_order_relaxed);
    }

private:
    /// One channel as the card describes it, resolved at activate().
    struct Channel {
        unsigned subdevice = 0;
        unsigned channel = 0;
        unsigned range = 0;
        ComediAref aref = ComediAref::Ground;
        ComediRange volts;
        std::uint32_t maxData = 1;
    };

    bool resolveAnalog(int subdevice, int channel, int range, ComediAref aref,
                       const char* channelKey, const char* subdeviceKey, const char* rangeKey,
                       Channel& out, std::string& error);
    bool readVolts(const Channel& channel, double& volts) noexcept;
    static ComediInstruction analogInstruction(ComediInstruction::Kind kind,
                                               const Channel& channel) noexcept;
    static ComediInstruction digitalInstruction(ComediInstruction::Kind kind, int subdevice,
                                                int channel) noexcept;
    /// Puts the input instructions (three conversions, the stop button) at @p at of m_list.
    int appendInputs(int at) noexcept;
    /// Converts the inputs at @p at of m_list into @p reading.
    void takeInputs(int at, JointReading& reading) noexcept;
    bool writeVolts(const Channel& channel, double volts) noexcept;
    bool writeSafeOutputs() noexcept;

    ComediDeviceConfig m_config;
    std::unique_ptr<ComediApi> m_api;
    bool m_configured = false;
    bool m_active = false;
    std::string m_boardName;
    std::array<Channel, 3> m_inputs;      ///< indexed by ComediInput
    std::array<Channel, 2> m_outputs;     ///< indexed by ComediOutput
    std::array<double, 2> m_safeVolts{};  ///< safe_pressure_bar through each valve's line
    bool m_hasStopButton = false;
    bool m_hasHeartbeat = false;
    bool m_heartbeatLevel = false;  ///< the level written last
    bool m_healthy = true;          ///< control thread
    /// The tick's instruction list: write() sends the valve outputs, the heartbeat and the
    /// next tick's input conversions in one call; read() then uses those conversions.
    std::array<ComediInstruction, ComediApi::kMaxInstructions> m_list{};
    int m_inputsAt = 0;         ///< where write() put the input instructions in m_list
    bool m_prefetched = false;  ///< m_list's inputs hold conversions not yet returned by read()
    /// The last failed read()/write() was a failed call to the card. Control thread.
    bool m_apiFailed = false;
    std::array<std::atomic<double>, 3> m_lastVolts;
    static_assert(std::atomic<double>::is_always_lock_free);
};

}  // namespace softcpm
