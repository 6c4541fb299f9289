# SPDX-License-Identifier: Apache-2.0
# The isa.symbols test: the files built for a wider instruction set (*_avx2.cpp, *_avx512.cpp)
# define no symbol that another file could also define. An inline function of a shared header
# emitted out of line there would be compiled for AVX2 or AVX-512, and the linker keeps one
# copy of each for the whole program: it could pick that one for the baseline code too, which
# then fails on a CPU without them. So every external symbol of such an object must be its own:
# named after its instruction set (sphereIntersectAvx2) or instantiated for its lane type
# (float __vector(8) for AVX2, float __vector(16) for AVX-512), which no other file uses.
#   cmake -DNM=nm "-DOBJECTS=a.o|b.o|..." -P check_isa_symbols.cmake
string(REPLACE "|" ";" objects "${OBJECTS}")
set(checked 0)
set(failures "")
foreach(object IN LISTS objects)
    if(NOT object MATCHES "_(avx2|avx512)\\.cpp\\.o$")
        continue()
    endif()
    set(isa ${CMAKE_MATCH_1})
    if(isa STREQUAL "avx2")
        set(own "Avx2|__vector\\(8\\)")
    else()
        set(own "Avx512|__vector\\(16\\)")
    endif()
    execute_process(COMMAND ${NM} -C --defined-only ${object}
        OUTPUT_VARIABLE listing RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "${NM} failed on ${object}")
    endif()
    math(EXPR checked "${checked} + 1")
    string(REPLACE "\n" ";" lines "${listing}")
    foreach(line IN LISTS lines)
        # "address TYPE name": upper-case types are external (T, W, V, B, D, R, u ...).
        if(line MATCHES "^[0-9a-f]+ ([A-Zu]) (.*)$")
            set(type "${CMAKE_MATCH_1}")
            set(name "${CMAKE_MATCH_2}")
            if(NOT name MATCHES "${own}")
                string(APPEND failures "\n  ${object}: ${type} ${name}")
            endif()
        endif()
    endforeach()
endforeach()
if(checked EQUAL 0)
    message(FATAL_ERROR "no *_avx2.cpp.o or *_avx512.cpp.o among the objects")
endif()
if(failures)
    message(FATAL_ERROR "symbols shared with other files, compiled for a wider instruction set:"
        "${failures}\nCall them from a flattened entry point, or move them to a baseline file.")
endif()
message(STATUS "${checked} objects: every external symbol is their instruction set's own")
