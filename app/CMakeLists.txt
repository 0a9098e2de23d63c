# softcpm_app: scenario files, run outputs, the paper reproduction and the executables. The
# only place that knows concrete controller, plant and device types.
add_library(softcpm_app STATIC
  JsonReader.h JsonReader.cpp
  StrictJsonParser.h StrictJsonParser.cpp
  Scenario.h Scenario.cpp
  PlantFamily.h PlantFamily.cpp
  Evaluation.h Evaluation.cpp
  ScenarioRunner.h ScenarioRunner.cpp
  RunOutputs.h RunOutputs.cpp
  PaperReproduction.h PaperReproduction.cpp
  CliCommands.h CliCommands.cpp
  IdentifiedModelFile.h IdentifiedModelFile.cpp
  GainsFile.h GainsFile.cpp
  CommissioningCommands.h CommissioningCommands.cpp
  DeviceConfigFile.h DeviceConfigFile.cpp
  SessionCommandLine.h SessionCommandLine.cpp
  SimulatedPatients.h SimulatedPatients.cpp
  AppRigFactory.h AppRigFactory.cpp
  RecordsCommands.h RecordsCommands.cpp
  LoadTest.h LoadTest.cpp
  ApplicationLog.h ApplicationLog.cpp
  ModbusTcpFramer.h ModbusTcpFramer.cpp
  ModbusRequestHandler.h ModbusRequestHandler.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(softcpm_app PUBLIC softcpm_ui softcpm_devices softcpm_sim softcpm_core Qt6::Core
  Threads::Threads)

add_executable(softcpm-cli cli_main.cpp)
target_link_libraries(softcpm-cli PRIVATE softcpm_app)
target_compile_definitions(softcpm-cli PRIVATE SOFTCPM_VERSION="${PROJECT_VERSION}")
install(TARGETS softcpm-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(softcpm gui_main.cpp)
target_link_libraries(softcpm PRIVATE softcpm_app)
target_compile_definitions(softcpm PRIVATE SOFTCPM_VERSION="${PROJECT_VERSION}")
install(TARGETS softcpm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The HIL server needs only the scenario reader and the Modbus server side, so it compiles those
# few sources itself instead of linking softcpm_app (and with it the records, the GUI and Qwt):
# it runs on a headless test PC with QtCore alone (test HilLinksNoGuiOrRecordsLibrary).
add_executable(softcpm-hil hil_main.cpp HilServer.h HilServer.cpp
  JsonReader.cpp StrictJsonParser.cpp Scenario.cpp ModbusTcpFramer.cpp ModbusRequestHandler.cpp)
target_link_libraries(softcpm-hil PRIVATE softcpm_devices softcpm_sim softcpm_core Qt6::Core
  Threads::Threads)
target_compile_definitions(softcpm-hil PRIVATE SOFTCPM_VERSION="${PROJECT_VERSION}")
install(TARGETS softcpm-hil RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Desktop integration (cmake/Packaging.cmake has the rest of the packaging).
install(FILES softcpm.desktop DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/applications)
install(FILES org.softcpm.softcpm.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/metainfo)
install(FILES softcpm.svg DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor/scalable/apps)
