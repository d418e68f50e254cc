# One warnings target that every project target links: -Wall -Wextra -Wpedantic,
# plus -Werror when UCHILE_WERROR is on (CI).
add_library(uchile_warnings INTERFACE)
target_compile_options(uchile_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Wimplicit-fallthrough
  $<$<BOOL:${UCHILE_WERROR}>:-Werror>)
