# SPDX-License-Identifier: MIT
# Uniform warnings for every aerocalc target.
function(aerocalc_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
                         # GCC 12 false positive on "literal" + std::string (GCC PR 105651)
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(AEROCALC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
