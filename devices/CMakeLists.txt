# softcpm_devices: the hardware interface and its implementations (the simulated joint first).
add_library(softcpm_devices STATIC
  JointDevice.h
  Calibration.h Calibration.cpp
  SimulatedJointDevice.h SimulatedJointDevice.cpp
  ClosedLoop.h ClosedLoop.cpp
  LoadEstimator.h
  ControlEngine.h ControlEngine.cpp
  EngineCommand.h
  EngineMode.h
  CalibrationMode.h CalibrationMode.cpp
  DeviceHandle.h DeviceHandle.cpp
  SimulationHooks.h
  IdentificationRun.h IdentificationRun.cpp
  WhatIfReplay.h WhatIfReplay.cpp
  FaultInjectingDevice.h FaultInjectingDevice.cpp
  MuscleLoadEstimator.h MuscleLoadEstimator.cpp
  ModbusRegisterMap.h
  ModbusJointDevice.h ModbusJointDevice.cpp
  ComediApi.h ComediApi.cpp
  ComediJointDevice.h ComediJointDevice.cpp
)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
find_library(COMEDI_LIBRARY NAMES comedi REQUIRED)
find_path(COMEDI_INCLUDE_DIR comedilib.h REQUIRED)
find_package(Threads REQUIRED)
target_include_directories(softcpm_devices PRIVATE "${COMEDI_INCLUDE_DIR}")
target_link_libraries(softcpm_devices PUBLIC softcpm_sim softcpm_core Threads::Threads
  PRIVATE PkgConfig::MODBUS "${COMEDI_LIBRARY}")
set_target_properties(softcpm_devices PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
