# softcpm_core: controllers, fuzzy inference, trajectories, metrics. C++20 + Eigen only, no Qt.
add_library(softcpm_core STATIC
  Units.h
  ParameterSpec.h ParameterSpec.cpp
  ParameterTable.h
  Trajectory.h
  SineTrajectory.h SineTrajectory.cpp
  CpmTrajectory.h CpmTrajectory.cpp
  TrackingMetrics.h TrackingMetrics.cpp
  ControlTypes.h
  Controller.h
  TunableController.h
  FuzzySurface13.h FuzzySurface13.cpp
  VelocityEstimator.h VelocityEstimator.cpp
  ValveLead.h ValveLead.cpp
  PressureMapping.h
  AstfcController.h AstfcController.cpp
  FsmcController.h FsmcController.cpp
  PidController.h PidController.cpp
  ControllerFactory.h ControllerFactory.cpp
  SafetyTypes.h SafetyTypes.cpp
  EngineSample.h
  SafetySupervisor.h SafetySupervisor.cpp
  MotionGenerator.h MotionGenerator.cpp
  CpmSession.h CpmSession.cpp
  IdentificationPlan.h IdentificationPlan.cpp
  IdentificationController.h IdentificationController.cpp
  Identification.h Identification.cpp
  LoopModel.h LoopModel.cpp
  RecordedTrajectory.h RecordedTrajectory.cpp
  SpscRing.h
)
target_include_directories(softcpm_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(softcpm_core PUBLIC Eigen3::Eigen)
set_target_properties(softcpm_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
