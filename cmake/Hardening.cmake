# Hardening of the executables for the Debian package (lintian's hardening checks): full RELRO
# and immediate binding at link time, for every target. Position-independent executables come
# from Debian's compiler default (gcc --enable-default-pie), checked by check_pie_supported.
# _FORTIFY_SOURCE=2 and -fstack-protector-strong are compile flags: adding them rebuilds the
# whole tree once; see docs/packaging.md.
include(CheckPIESupported)
check_pie_supported(LANGUAGES CXX)
add_link_options(LINKER:-z,relro LINKER:-z,now)
