# Fuzz harnesses: one LLVMFuzzerTestOneInput per file. With SOFTCPM_FUZZ (clang, scripts/fuzz.sh)
# each becomes a libFuzzer executable fuzz_NAME; in the normal build each is linked into a
# replay runner fuzz_replay_NAME that CTest runs over tests/fuzz/corpus/NAME (the seeds) and
# tests/fuzz/regressions/NAME (every input that once crashed), see docs/fuzzing.md.
set(SOFTCPM_FUZZ_HARNESSES scenario_json plant_json samples_csv device_config modbus_server)
set(fuzz_libs_scenario_json softcpm_app)
set(fuzz_libs_plant_json softcpm_app)
set(fuzz_libs_samples_csv softcpm_records)
set(fuzz_libs_device_config softcpm_app)
set(fuzz_libs_modbus_server softcpm_app)

foreach(harness IN LISTS SOFTCPM_FUZZ_HARNESSES)
  set(sources fuzz_${harness}.cpp FuzzSupport.h FuzzRun.h)
  if(SOFTCPM_FUZZ)
    add_executable(fuzz_${harness} ${sources})
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    set(target fuzz_${harness})
  else()
    add_executable(fuzz_replay_${harness} ${sources} FuzzReplayMain.cpp)
    set(target fuzz_replay_${harness})
    add_test(NAME Fuzz.Replay.${harness}
      COMMAND fuzz_replay_${harness} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness}
              ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness})
    set_tests_properties(Fuzz.Replay.${harness} PROPERTIES TIMEOUT 300
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  target_link_libraries(${target} PRIVATE ${fuzz_libs_${harness}})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
