cmake_minimum_required(VERSION 3.20)
project(walker VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# No -ffast-math: results must be bit-identical across runs and thread counts.
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# --- Dependencies: Debian packages only, nothing downloaded at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_get_variable(ODE_PRECISION ode precision)
if(NOT ODE_PRECISION STREQUAL "dDOUBLE")
  message(FATAL_ERROR "ODE must be built in double precision (found '${ODE_PRECISION}')")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
# Optional: mpirun -n N walker <command> spreads every batch over N ranks (search/distributed.hpp).
option(WALKER_MPI "build with MPI (mpirun -n N walker ...); Debian libopenmpi-dev openmpi-bin" OFF)
if(WALKER_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Optional, on where pybind11 is installed: the Python module (import walker; experiments/python/).
# Debian pybind11-dev python3-dev; its tests need python3-pytest python3-numpy python3-pandas.
# pybind11 builds for the Python3 found first (Python3_EXECUTABLE), the one the tests run.
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_Development.Module_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
option(WALKER_PYTHON "build the Python module (import walker); needs pybind11" ${pybind11_FOUND})
if(WALKER_PYTHON)
  find_package(pybind11 CONFIG REQUIRED)
  # The module is a shared object and links the static libraries below: they are compiled
  # position-independent, without semantic interposition (so GCC still inlines within them).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endif()

# --- Build facts recorded in every result table's context block, refreshed at every build.
add_custom_target(walker_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DIN=${CMAKE_SOURCE_DIR}/core/build_info.hpp.in
    -DOUT=${CMAKE_BINARY_DIR}/generated/core/build_info.hpp -DPROJECT_VERSION=${PROJECT_VERSION}
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID}
    -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION} -P ${CMAKE_SOURCE_DIR}/core/build_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/core/build_info.hpp
  COMMENT "build facts")

# The binary finds its data at run time (core/data_paths.hpp); only the tests are told where
# the checkout and the reference folder are.
set(WALKER_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/../shared/reference" CACHE PATH "thesis reference folder (tests)")
set(WALKER_SOURCE_DIR "${CMAKE_SOURCE_DIR}")

# A library whose folder holds no source yet still gets a target.
file(WRITE ${CMAKE_BINARY_DIR}/generated/empty.cpp "// intentionally empty\n")
function(walker_sources out dir)
  file(GLOB_RECURSE found CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER found EXCLUDE REGEX ".*/main\\.cpp$")
  if(NOT found)
    set(found ${CMAKE_BINARY_DIR}/generated/empty.cpp)
  endif()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# --- Compile time: each library is built as a few unity files (its .cpp files included
# batch by batch into one), so that nlohmann/json's templates are instantiated once per batch,
# not once per file. Results do not depend on it (no -ffast-math: IEEE arithmetic whatever the
# inlining). File-local names must therefore be unique within a library.
option(WALKER_UNITY "build the libraries as unity batches (compile time only)" ON)
set(WALKER_UNITY_BATCH 8 CACHE STRING "source files per unity batch")
function(walker_unity target)
  if(WALKER_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${WALKER_UNITY_BATCH})
  endif()
endfunction()

# --- Libraries. Dependencies point one way: core <- sim <- search <- experiments.
walker_sources(CORE_SOURCES core)
add_library(walker_core STATIC ${CORE_SOURCES})
walker_unity(walker_core)
add_dependencies(walker_core walker_build_info)
target_include_directories(walker_core PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(walker_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

walker_sources(SIM_SOURCES sim)
add_library(walker_sim STATIC ${SIM_SOURCES})
walker_unity(walker_sim)
target_link_libraries(walker_sim PUBLIC walker_core PkgConfig::ODE Threads::Threads)

walker_sources(SEARCH_SOURCES search)
add_library(walker_search STATIC ${SEARCH_SOURCES})
walker_unity(walker_search)
target_link_libraries(walker_search PUBLIC walker_sim NLopt::nlopt OpenMP::OpenMP_CXX)
if(WALKER_MPI)
  target_link_libraries(walker_search PUBLIC MPI::MPI_CXX)
  target_compile_definitions(walker_search PUBLIC WALKER_MPI=1)
endif()

walker_sources(EXPERIMENTS_SOURCES experiments)
list(FILTER EXPERIMENTS_SOURCES EXCLUDE REGEX ".*/experiments/python/.*")  # the Python module: its own target
# The replay viewer's page, style and script, embedded into the binary.
set(VIEWER_ASSETS ${CMAKE_SOURCE_DIR}/experiments/viewer/viewer.html ${CMAKE_SOURCE_DIR}/experiments/viewer/viewer.css
                  ${CMAKE_SOURCE_DIR}/experiments/viewer/viewer.js)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/generated/viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_SOURCE_DIR}/experiments/viewer
          -DOUT=${CMAKE_BINARY_DIR}/generated/viewer_assets.cpp -P ${CMAKE_SOURCE_DIR}/experiments/viewer/embed.cmake
  DEPENDS ${VIEWER_ASSETS} ${CMAKE_SOURCE_DIR}/experiments/viewer/embed.cmake
  COMMENT "Embedding the replay viewer")
add_library(walker_experiments STATIC ${EXPERIMENTS_SOURCES} ${CMAKE_BINARY_DIR}/generated/viewer_assets.cpp)
walker_unity(walker_experiments)
target_link_libraries(walker_experiments PUBLIC walker_search)
# three.js is read at run time by walker view (experiments/viewer/viewer_page.hpp): only a warning here.
find_file(WALKER_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
          DOC "three.js classic build (Debian libjs-three)")
if(NOT WALKER_THREE_JS)
  message(WARNING "libjs-three not found: walker view and --view will need --three_js PATH (apt-get install libjs-three)")
endif()

add_executable(walker experiments/cli/main.cpp)
target_link_libraries(walker PRIVATE walker_experiments)

# cmake --install: the binary, and its data under share/walker (core/data_paths.hpp).
include(GNUInstallDirs)
install(TARGETS walker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY core/data DESTINATION ${CMAKE_INSTALL_DATADIR}/walker/core)
install(DIRECTORY experiments/data DESTINATION ${CMAKE_INSTALL_DATADIR}/walker/experiments)

# --- Tests: one GoogleTest executable per tests/<lib>/test_*.cpp file.
enable_testing()
include(GoogleTest)
foreach(lib core sim search experiments)
  file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS tests/${lib}/test_*.cpp)
  # The mpirun tests (test_mpi_*.cpp) exist only in the MPI build.
  if(NOT WALKER_MPI)
    list(FILTER TEST_SOURCES EXCLUDE REGEX ".*/test_mpi_[^/]*\\.cpp$")
  endif()
  foreach(src ${TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    set(target ${lib}_${name})
    add_executable(${target} ${src})
    if(lib STREQUAL "experiments")
      target_link_libraries(${target} PRIVATE walker_experiments GTest::gtest_main)
    else()
      target_link_libraries(${target} PRIVATE walker_${lib} GTest::gtest_main)
    endif()
    target_compile_definitions(${target} PRIVATE
      WALKER_REFERENCE_DIR="${WALKER_REFERENCE_DIR}" WALKER_SOURCE_DIR="${WALKER_SOURCE_DIR}")
    if(lib STREQUAL "experiments")
      # CLI tests run the real binary.
      target_compile_definitions(${target} PRIVATE WALKER_BINARY="$<TARGET_FILE:walker>")
      if(WALKER_MPI)
        target_compile_definitions(${target} PRIVATE WALKER_MPIEXEC="${MPIEXEC_EXECUTABLE}")
      endif()
      add_dependencies(${target} walker)
    endif()
    # Labels: "smoke" for the tests that run the walker binary (command-level runs), "unit" for
    # the rest: ctest -L unit runs in seconds.
    file(READ ${src} test_text)
    if(test_text MATCHES "walker_process.hpp")
      set(test_label smoke)
    else()
      set(test_label unit)
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${test_label}
      ENVIRONMENT "WALKER_DATA_DIR=${CMAKE_SOURCE_DIR}")
  endforeach()
endforeach()

find_package(Python3 COMPONENTS Interpreter)
# --- The layout: no file includes against the direction of core <- sim <- search <- experiments
# (and of the rooms inside experiments/). tests/layout/include_direction.py states the rules.
if(Python3_Interpreter_FOUND)
  add_test(NAME layout_include_direction
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/layout/include_direction.py ${CMAKE_SOURCE_DIR})
  add_test(NAME layout_include_direction_self_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/layout/include_direction.py --self-test)
  set_tests_properties(layout_include_direction layout_include_direction_self_test PROPERTIES LABELS unit)
endif()

# --- The replay viewer in a real browser (headless chromium): skipped without chromium.
if(Python3_Interpreter_FOUND)
  add_test(NAME viewer_browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/viewer/browser_test.py
                   --walker $<TARGET_FILE:walker> --work ${CMAKE_BINARY_DIR}/viewer_browser_test)
  set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS smoke
                       ENVIRONMENT "WALKER_DATA_DIR=${CMAKE_SOURCE_DIR}")
else()
  add_test(NAME viewer_browser COMMAND sh -c "echo 'viewer_browser: python3 not found (apt-get install python3)'; exit 1")
endif()

# --- The Python module (import walker; experiments/python/): walker/_walker*.so and the package's
# Python in <build>/python, importable with PYTHONPATH=<build>/python; its tests (tests/python/,
# pytest) run by ctest.
if(WALKER_PYTHON)
  set(WALKER_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
  # Its own target, outside the libraries' sources (their unity batches too).
  pybind11_add_module(walker_python MODULE NO_EXTRAS experiments/python/walker_module.cpp)
  set_target_properties(walker_python PROPERTIES OUTPUT_NAME _walker LIBRARY_OUTPUT_DIRECTORY ${WALKER_PYTHON_DIR}/walker)
  target_link_libraries(walker_python PRIVATE walker_experiments)
  target_link_options(walker_python PRIVATE -Wl,--exclude-libs,ALL)  # export the module's entry point only
  add_custom_command(TARGET walker_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_SOURCE_DIR}/experiments/python/walker/__init__.py
            ${WALKER_PYTHON_DIR}/walker/__init__.py
    COMMENT "The walker package beside its module")
  # The build tree's package knows its checkout (the data of a module that is not installed).
  file(WRITE ${WALKER_PYTHON_DIR}/walker/_build_tree.py
       "# Written by CMake, in the build folder only: the checkout this module was built from.\nSOURCE_DIR = \"${CMAKE_SOURCE_DIR}\"\n")
  # cmake --install: beside the other packages of Debian's python3 (its sys.path has
  # <prefix>/lib/python3.X/dist-packages); the data under share/walker, found from there.
  set(WALKER_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE PATH "where cmake --install puts the walker package, relative to the prefix")
  install(TARGETS walker_python LIBRARY DESTINATION ${WALKER_PYTHON_INSTALL_DIR}/walker)
  install(FILES experiments/python/walker/__init__.py DESTINATION ${WALKER_PYTHON_INSTALL_DIR}/walker)
  add_test(NAME python_walker COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/python/run_tests.py)
  set_tests_properties(python_walker PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS smoke
    ENVIRONMENT "PYTHONPATH=${WALKER_PYTHON_DIR};WALKER_BINARY=$<TARGET_FILE:walker>;WALKER_BUILD_DIR=${CMAKE_BINARY_DIR}")
endif()
