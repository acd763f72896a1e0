# CheckUndefinedSymbols.cmake: run as `cmake -DLIBRARY=<lib.so> -DSEARCH_DIRS=<dirs> -P ...`
# after linking a shared library. Resolves every symbol of the library against the
# libraries it needs (`ldd -r`) and fails, naming the symbols, when any stays undefined:
# OpenFOAM would otherwise fail only when it loads the library inside a solver.
# On failure the library is removed, so that it is linked again by the next build.

if(NOT LIBRARY OR NOT EXISTS "${LIBRARY}")
    message(FATAL_ERROR "CheckUndefinedSymbols: no library '${LIBRARY}'")
endif()
find_program(LDD ldd)
if(NOT LDD)
    message(WARNING "CheckUndefinedSymbols: ldd not found, undefined symbols not checked")
    return()
endif()

set(_path "${SEARCH_DIRS}")
if(DEFINED ENV{LD_LIBRARY_PATH} AND NOT "$ENV{LD_LIBRARY_PATH}" STREQUAL "")
    set(_path "${_path}:$ENV{LD_LIBRARY_PATH}")
endif()
string(REPLACE ";" ":" _path "${_path}")
set(ENV{LD_LIBRARY_PATH} "${_path}")

execute_process(COMMAND "${LDD}" -r "${LIBRARY}"
    OUTPUT_VARIABLE _out ERROR_VARIABLE _err RESULT_VARIABLE _rc)
set(_all "${_out}\n${_err}")

string(REGEX MATCHALL "undefined symbol: [^ \t\n(]+" _undef "${_all}")
string(REGEX MATCHALL "[^ \t\n]+ => not found" _missing "${_all}")

if(_undef OR _missing OR NOT _rc EQUAL 0)
    set(_names "")
    find_program(CXXFILT c++filt)
    foreach(_u IN LISTS _undef)
        string(REPLACE "undefined symbol: " "" _sym "${_u}")
        if(CXXFILT)
            execute_process(COMMAND "${CXXFILT}" "${_sym}" OUTPUT_VARIABLE _sym
                OUTPUT_STRIP_TRAILING_WHITESPACE)
        endif()
        string(APPEND _names "    ${_sym}\n")
    endforeach()
    foreach(_m IN LISTS _missing)
        string(APPEND _names "    needed library ${_m}\n")
    endforeach()
    file(REMOVE "${LIBRARY}")
    message(FATAL_ERROR
        "${LIBRARY} does not resolve against OpenFOAM's libraries "
        "(LD_LIBRARY_PATH=${_path}; ldd exit code ${_rc}):\n${_names}"
        "Likely causes: headers of another OpenFOAM version than the libraries "
        "(OpenFOAM_SRC vs OpenFOAM_LIBBIN), other ABI flags (label size, precision), "
        "or a library missing from the link line. The library was removed.")
endif()
message(STATUS "CheckUndefinedSymbols: ${LIBRARY}: all symbols resolve")
