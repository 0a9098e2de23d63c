# Every visible string is translated: copies the .ts files, lets lupdate add what the sources
# have now (a new tr() string arrives unfinished), and fails on any unfinished or empty entry.
#   cmake -DLUPDATE=... -DSOURCE_DIR=... -DWORK_DIR=... -P CheckTranslations.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(failed FALSE)
foreach(lang en de zh_TW)
  set(ts "${WORK_DIR}/softcpm_${lang}.ts")
  file(COPY_FILE "${SOURCE_DIR}/translations/softcpm_${lang}.ts" "${ts}")
  set(extra "")
  if(lang STREQUAL "en")
    set(extra -pluralonly)
  endif()
  execute_process(
    COMMAND "${LUPDATE}" -no-obsolete -locations none -source-language en -target-language ${lang}
            ${extra} -extensions cpp,h -I "${SOURCE_DIR}" "${SOURCE_DIR}/ui" "${SOURCE_DIR}/app"
            -ts "${ts}"
    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(SEND_ERROR "lupdate failed for ${lang}: ${err}")
  endif()
  file(READ "${ts}" text)
  string(REGEX MATCHALL "<source>[^<]*</source>[^<]*(<comment>[^<]*</comment>[^<]*)?<translation type=\"unfinished\"" unfinished "${text}")
  string(REGEX MATCHALL "<translation></translation>|<translation/>|<numerusform></numerusform>" empty "${text}")
  list(LENGTH unfinished n_unfinished)
  list(LENGTH empty n_empty)
  if(n_unfinished GREATER 0 OR n_empty GREATER 0)
    set(failed TRUE)
    list(SUBLIST unfinished 0 5 first)
    message(SEND_ERROR "softcpm_${lang}.ts: ${n_unfinished} unfinished and ${n_empty} empty "
                       "translations (run scripts/update-translations.sh and translate): ${first}")
  else()
    message(STATUS "softcpm_${lang}.ts: complete")
  endif()
endforeach()
