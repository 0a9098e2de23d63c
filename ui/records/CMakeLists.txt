# softcpm_records: the clinic's records through Qt SQL (SQLite by default, PostgreSQL for a
# shared record): schema and migrations, users, roles and audit, patients, prescriptions,
# sessions, and the writer thread that stores the engine's 1 kHz samples. No widgets.
add_library(softcpm_records STATIC
  RecordTypes.h RecordTypes.cpp
  PasswordHasher.h PasswordHasher.cpp
  Schema.h Schema.cpp
  PrivateFiles.h PrivateFiles.cpp
  Database.h Database.cpp
  RecordStore.h RecordStore.cpp
  TherapyPlan.h TherapyPlan.cpp
  SessionMetrics.h SessionMetrics.cpp
  SessionRecorder.h SessionRecorder.cpp
  SampleSchema.h SampleSchema.cpp
  SampleBlockCodec.h SampleBlockCodec.cpp
  SampleStorage.h SampleStorage.cpp
  MigrationProgress.h
  SessionExport.h SessionExport.cpp
  SessionHdf5Export.h SessionHdf5Export.cpp
  SessionArchive.h SessionArchive.cpp
)
find_package(Threads REQUIRED)
# PBKDF2-HMAC-SHA256 for the password hashes (Debian: libssl-dev).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# The session recorder's sample INSERTs use the SQLite API on Qt's own connection (Qt's
# binding costs more than SQLite's insert); Qt's SQLite plugin links this same system library.
find_package(SQLite3 REQUIRED)
# The sample blocks are compressed with zstd (Debian: libzstd-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# HDF5 export for engineers (Debian: libhdf5-dev, the serial build).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
target_include_directories(softcpm_records PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(softcpm_records PUBLIC softcpm_core Qt6::Core Qt6::Sql
  Qt6::Network Threads::Threads SQLite::SQLite3 OpenSSL::Crypto PkgConfig::ZSTD PkgConfig::HDF5)
