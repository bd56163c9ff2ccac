# Test suite: GoogleTest executables registered with CTest. Each part has its own folder.
find_package(GTest REQUIRED)
include(GoogleTest)

# /usr/bin/python3 is Debian's, with python3-vtk9, numpy and matplotlib (a pyenv python3 on PATH
# may lack them).
find_program(SEICHE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SEICHE_PYTHON)
  find_program(SEICHE_PYTHON python3 REQUIRED)
endif()

# seiche_add_test(NAME SOURCES a.cpp b.cpp LIBS seiche_sph ... [LABELS slow])
function(seiche_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main seiche_warnings)
  target_compile_definitions(${name} PRIVATE SEICHE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SEICHE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # One OpenMP thread per test: ctest runs tests side by side on the 2 cores, and oversubscribed
  # OpenMP barriers are many times slower. Tests of thread-count independence set threads
  # themselves.
  # (An empty LABELS value would vanish from the list and make "ENVIRONMENT" the label: only
  # pass LABELS when there are some.)
  set(props ENVIRONMENT "OMP_NUM_THREADS=1")
  if(ARG_LABELS)
    list(APPEND props LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

foreach(part core config geometry io sph seismic fem coupling integration fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
