# The symbol rule (docs/DETERMINISM.md): the run phase calls no libm function that IEEE 754 does not require to be
# correctly rounded (exp, log, pow, hypot, the trigonometric and hyperbolic functions, erf, lgamma, ... in every
# precision, their _finite and vector variants), because those give other bits on another C library or processor.
# sqrt, fabs, floor, ldexp, frexp and the like are exact and allowed. Lists every undefined reference of the given
# static libraries (only the archive members matching MEMBERS, if given) that names such a function.
# Usage: cmake -DNM=<nm> -DLIBRARIES="<a.a>|<b.a>" [-DMEMBERS=<regex>] [-DEXPECT="exp|log"] -P check_libm_symbols.cmake
#   EXPECT (the negative control): succeed only if exactly these functions are reported, each at least once.
string(REPLACE "|" ";" libraries "${LIBRARIES}")
set(functions "exp|exp2|exp10|expm1|log|log2|log10|log1p|logb|pow|powr|hypot|cbrt|sin|cos|tan|sincos|asin|acos|atan|atan2|sinh|cosh|tanh|asinh|acosh|atanh|erf|erfc|lgamma|lgamma_r|tgamma")
set(forbidden "^((${functions})(f|l|f32|f64)?|__(${functions})(f|l)?_finite|_ZGV[a-zA-Z0-9]+_(${functions})f?)(@.*)?$")

set(found "")
set(found_names "")
foreach(library ${libraries})
  if(NOT EXISTS "${library}")
    message(FATAL_ERROR "${library}: no such library (build the tree first)")
  endif()
  execute_process(COMMAND ${NM} -A --undefined-only "${library}" OUTPUT_VARIABLE listing RESULT_VARIABLE status
                  ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${NM} ${library}: ${errors}")
  endif()
  string(REPLACE "\n" ";" lines "${listing}")
  foreach(line ${lines})
    # "<archive>:<member>:   U <symbol>"
    if(line MATCHES "^(.*):([^:]+):[ \t]+U[ \t]+([^ \t]+)$")
      set(member "${CMAKE_MATCH_2}")
      set(symbol "${CMAKE_MATCH_3}")
      if(MEMBERS AND NOT member MATCHES "${MEMBERS}")
        continue()
      endif()
      if(symbol MATCHES "${forbidden}")
        get_filename_component(archive "${library}" NAME)
        list(APPEND found "${archive}(${member}) calls ${symbol}")
        string(REGEX REPLACE "@.*$" "" bare "${symbol}")
        list(APPEND found_names "${bare}")
      endif()
    endif()
  endforeach()
endforeach()

list(REMOVE_DUPLICATES found_names)
if(DEFINED EXPECT)
  string(REPLACE "|" ";" expected "${EXPECT}")
  list(SORT expected)
  list(SORT found_names)
  if(NOT "${found_names}" STREQUAL "${expected}")
    message(FATAL_ERROR "the negative control should report exactly ${expected}, and it reports: ${found_names}")
  endif()
  list(JOIN found "\n  " text)
  message(STATUS "refused, as it must be:\n  ${text}")
elseif(found)
  list(JOIN found "\n  " text)
  message(FATAL_ERROR "libm functions that are not correctly rounded, in the run phase:\n  ${text}\n"
                      "use elementary/ (double) or nn/'s exp_f32 and log1p_f32 (float) instead")
endif()
