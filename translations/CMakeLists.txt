# The user interface in English, German and Traditional Chinese. scripts/update-translations.sh
# runs lupdate over ui/ and app/ (new strings arrive unfinished); lrelease runs at build time and
# the .qm files are compiled into softcpm_ui under :/i18n, so the GUI and every Qt test that links
# softcpm_ui find them (LanguageManager loads :/i18n/softcpm_<code>.qm).
set(softcpm_ts_files
  "${CMAKE_CURRENT_SOURCE_DIR}/softcpm_en.ts"
  "${CMAKE_CURRENT_SOURCE_DIR}/softcpm_de.ts"
  "${CMAKE_CURRENT_SOURCE_DIR}/softcpm_zh_TW.ts")
qt_add_lrelease(softcpm_ui TS_FILES ${softcpm_ts_files} QM_FILES_OUTPUT_VARIABLE softcpm_qm_files)
qt_add_resources(softcpm_ui "softcpm_translations" PREFIX /i18n BASE "${CMAKE_CURRENT_BINARY_DIR}"
  FILES ${softcpm_qm_files})
