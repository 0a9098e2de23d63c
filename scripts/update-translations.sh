#!/bin/sh
# Re-reads every tr() string of the ui and app sources into translations/*.ts.
#   scripts/update-translations.sh
# German and Traditional Chinese get every string (new ones unfinished until translated with
# Qt Linguist); English is the source language, so its file holds only plural forms.
# Strings that left the sources are dropped (-no-obsolete); no line numbers (-locations none),
# so the files change only when texts do.
set -eu
cd "$(dirname "$0")/.."
LUPDATE=${LUPDATE:-$(command -v lupdate6 || command -v /usr/lib/qt6/bin/lupdate || echo lupdate)}
SOURCES="ui app"
OPTIONS="-no-obsolete -locations none -source-language en -extensions cpp,h -I ."
"$LUPDATE" $OPTIONS -target-language de $SOURCES -ts translations/softcpm_de.ts
"$LUPDATE" $OPTIONS -target-language zh_TW $SOURCES -ts translations/softcpm_zh_TW.ts
"$LUPDATE" $OPTIONS -target-language en -pluralonly $SOURCES -ts translations/softcpm_en.ts
