cmake_minimum_required(VERSION 3.25)
project(ilamesh VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "All-quad and all-hex meshing with the Intelligent Local Approach")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ILA_WERROR "Treat compiler warnings as errors" OFF)
option(ILA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ILA_BUILD_TESTS "Build the test suite" ON)
option(ILA_BUILD_BENCH "Build the benchmarks" ON)
option(ILA_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(muparser REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# libgmsh-dev ships no CMake package: locate it by hand. Only src/io uses it.
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
# TetGen (libtet1.5-dev, no CMake package either): the constrained tetrahedraliser of the
# boundary-changing last resort of `ila hex`. Only src/geometry/tetrahedralise.cpp uses it.
find_library(TET_LIBRARY NAMES tet REQUIRED)
find_path(TET_INCLUDE_DIR tetgen.h REQUIRED)

# Warnings and sanitizers travel on an interface target so every project target gets the same flags.
add_library(ila_flags INTERFACE)
target_compile_options(ila_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(ILA_WERROR)
  target_compile_options(ila_flags INTERFACE -Werror)
endif()
if(ILA_SANITIZE)
  target_compile_options(ila_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(ila_flags INTERFACE -fsanitize=address,undefined)
endif()
if(ILA_FUZZ)
  # Everything is instrumented for coverage and checked by ASan + UBSan; only the fuzz/
  # executables link libFuzzer's main (-fsanitize=fuzzer, in fuzz/CMakeLists.txt).
  target_compile_options(ila_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(ila_flags INTERFACE -fsanitize=address,undefined)
endif()

# The library: one folder per responsibility under src/ (see README "Architecture").
file(GLOB_RECURSE ILA_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
# The Gmsh SDK adapter is a plugin loaded on demand (src/io/gmsh_plugin.cpp): libgmsh pulls in
# ~100 libraries (OpenCASCADE, ...) whose loading cost ~0.2 s at every start, which inputs that
# need no CAD (JSON polygons, meshes) should not pay.
list(REMOVE_ITEM ILA_SOURCES ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh.cpp
     ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh_swept.cpp
     ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh_ring.cpp
     ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh_surface.cpp
     ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh_layered.cpp)
add_library(ila ${ILA_SOURCES})
add_library(ila::ila ALIAS ila)
set_target_properties(ila PROPERTIES EXPORT_NAME ila OUTPUT_NAME ilamesh POSITION_INDEPENDENT_CODE ON)
target_include_directories(ila
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ila PRIVATE $<BUILD_INTERFACE:ila_flags> Eigen3::Eigen TBB::tbb muparser::muparser
                      nlohmann_json::nlohmann_json fmt::fmt ${TET_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(ila SYSTEM PRIVATE ${TET_INCLUDE_DIR})
target_compile_definitions(ila PUBLIC ILA_VERSION="${PROJECT_VERSION}")

# The plugin: the adapter with its own copy of the few library functions it calls (hidden, only
# the entry point is exported), linked to libgmsh. Looked up at run time in the build tree, then
# in the install libdir (ILA_GMSH_PLUGIN in the environment overrides both).
add_library(ila_gmsh MODULE ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh.cpp
                            ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh_swept.cpp
                            ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh_ring.cpp
     ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh_surface.cpp
     ${PROJECT_SOURCE_DIR}/src/io/geometry_gmsh_layered.cpp)
set_target_properties(ila_gmsh PROPERTIES OUTPUT_NAME ilamesh_gmsh PREFIX "lib")
target_include_directories(ila_gmsh PRIVATE ${PROJECT_SOURCE_DIR}/src ${GMSH_INCLUDE_DIR})
target_link_libraries(ila_gmsh PRIVATE ila ila_flags fmt::fmt ${GMSH_LIBRARY})
target_link_options(ila_gmsh PRIVATE -Wl,--exclude-libs,ALL)
target_compile_definitions(ila PRIVATE
  ILA_GMSH_PLUGIN_BUILD="$<TARGET_FILE:ila_gmsh>"
  ILA_GMSH_PLUGIN_INSTALL="${CMAKE_INSTALL_FULL_LIBDIR}/$<TARGET_FILE_NAME:ila_gmsh>")
# zlib: src/io reads zlib-compressed .vtu (meshio's and ParaView's default).
find_package(ZLIB REQUIRED)
target_link_libraries(ila PRIVATE ZLIB::ZLIB)

# The command-line tool.
file(GLOB ILA_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp)
add_executable(ila_cli ${ILA_APP_SOURCES})
set_target_properties(ila_cli PROPERTIES OUTPUT_NAME ila)
target_link_libraries(ila_cli PRIVATE ila ila_flags CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(ila_cli ila_gmsh)

install(TARGETS ila EXPORT ilameshTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ila_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ila_gmsh LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ila DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
include(CMakePackageConfigHelpers)
install(EXPORT ilameshTargets NAMESPACE ila:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ilamesh)
configure_package_config_file(cmake/ilameshConfig.cmake.in ${PROJECT_BINARY_DIR}/ilameshConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ilamesh)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ilameshConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ilameshConfig.cmake ${PROJECT_BINARY_DIR}/ilameshConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ilamesh)

if(ILA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ILA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ILA_FUZZ)
  add_subdirectory(fuzz)
endif()
