# softcpm_session: the one session runner of the GUI and softcpm-cli session, the RigFactory
# interface it builds rigs through, and the one device-spec parser. QtCore only (no widgets):
# records and the engine meet here.
add_library(softcpm_session STATIC
  DeviceSpec.h DeviceSpec.cpp
  RigFactory.h
  SessionRunner.h SessionRunner.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(softcpm_session PUBLIC softcpm_records softcpm_devices softcpm_core
  Qt6::Core Qt6::Network Threads::Threads)
