# The git revision is read at configure time; `make` re-configures when HEAD moves (see CMAKE_CONFIGURE_DEPENDS).
set(NORTHSEEK_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=10 HEAD
                    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                    OUTPUT_VARIABLE NORTHSEEK_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET RESULT_VARIABLE _ns_git_rc)
    if(NOT _ns_git_rc EQUAL 0 OR NORTHSEEK_GIT_REVISION STREQUAL "")
        set(NORTHSEEK_GIT_REVISION "unknown")
    endif()
    if(EXISTS ${CMAKE_SOURCE_DIR}/.git/HEAD)
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/.git/HEAD)
    endif()
    if(EXISTS ${CMAKE_SOURCE_DIR}/.git/refs/heads/main)
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/.git/refs/heads/main)
    endif()
endif()
