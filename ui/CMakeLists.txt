add_subdirectory(records)
add_subdirectory(session)

# softcpm_ui: Qt Widgets and Qwt views. Knows interfaces (RigFactory, JointDevice, Controller),
# not concrete devices.
add_library(softcpm_ui STATIC
  TrackingPlotRenderer.h TrackingPlotRenderer.cpp
  RingSeriesData.h RingSeriesData.cpp
  LivePlot.h LivePlot.cpp
  PlotPanel.h PlotPanel.cpp
  FaultText.h FaultText.cpp
  SessionReport.h SessionReport.cpp
  LanguageManager.h LanguageManager.cpp
  AppContext.h AppContext.cpp
  SessionHost.h SessionHost.cpp
  InactivityWatcher.h InactivityWatcher.cpp
  LoginDialog.h LoginDialog.cpp
  MotionPreview.h MotionPreview.cpp
  SessionSetupPage.h SessionSetupPage.cpp
  SessionProgressPanel.h SessionProgressPanel.cpp
  GainMargins.h GainMargins.cpp
  MarginWarning.h MarginWarning.cpp
  TuningPanel.h TuningPanel.cpp
  ControllerInternalsView.h ControllerInternalsView.cpp
  GatedWizardPage.h
  CalibrationWizard.h CalibrationWizard.cpp
  BodePlot.h BodePlot.cpp
  IdentificationWizard.h IdentificationWizard.cpp
  WhatIfPanel.h WhatIfPanel.cpp
  PlotCurves.h PlotCurves.cpp
  CommissioningPage.h CommissioningPage.cpp
  TrainingPanel.h TrainingPanel.cpp
  PatientsPage.h PatientsPage.cpp
  TherapyPlanDialog.h TherapyPlanDialog.cpp
  SessionsPage.h SessionsPage.cpp
  ReplayPlotWindow.h ReplayPlotWindow.cpp
  ProgressView.h ProgressView.cpp
  UsersPage.h UsersPage.cpp
  AuditPage.h AuditPage.cpp
  SettingsDialog.h SettingsDialog.cpp
  MainWindow.h MainWindow.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(softcpm_ui PUBLIC softcpm_session softcpm_records softcpm_devices softcpm_core Qt6::Widgets
  Qt6::Svg Qwt::Qwt Threads::Threads)
