# One place for compiler flags, applied per target so third-party headers stay quiet (SYSTEM includes).
function(northseek_target_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wshadow=local) # GCC spelling; clang (make fuzz) rejects it
    endif()
    if(NORTHSEEK_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()

if(NORTHSEEK_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_program(NORTHSEEK_CCACHE ccache)
if(NORTHSEEK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${NORTHSEEK_CCACHE})
endif()
