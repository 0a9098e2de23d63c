# Hardening of the executables for the Debian package (lintian's hardening checks): full RELRO
# and immediate binding at link time, for every target. Position-independent executables come
# from Debian's compiler default (gcc --enable-default-pie), checked by check_pie_supported.
# _FORTIFY_SOURCE=2 (checked variants of memcpy, snprintf, ...) needs the optimiser, so it is
# left out of Debug builds; neither flag goes into the sanitizer builds of the fuzz harnesses,
# where ASan does the checking. Debian's gcc enables neither by default.
include(CheckPIESupported)
check_pie_supported(LANGUAGES CXX)
add_link_options(LINKER:-z,relro LINKER:-z,now)
if(NOT SOFTCPM_FUZZ)
  add_compile_options(-fstack-protector-strong $<$<NOT:$<CONFIG:Debug>>:-D_FORTIFY_SOURCE=2>)
endif()
