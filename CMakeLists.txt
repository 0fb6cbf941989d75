cmake_minimum_required(VERSION 3.18)
project(seaload VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEALOAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEALOAD_BUILD_TESTS "Build the test suite" ON)
option(SEALOAD_BUILD_BENCH "Build the benchmark programs" ON)
option(SEALOAD_WARNINGS_AS_ERRORS "Treat compiler warnings in seaload's own code as errors (CI)" OFF)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(CRYPTO REQUIRED IMPORTED_TARGET libcrypto)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
# OpenBLAS's OpenMP build: its threads are our OpenMP threads (the pthread build's idle workers
# spin beside the OpenMP loops of the influence-matrix assembly, about 20 % slower on 2 cores).
set(ENV{PKG_CONFIG_PATH} "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-openmp/pkgconfig:$ENV{PKG_CONFIG_PATH}")
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)

# Warnings apply to our code only.
set(SEALOAD_WARNINGS -Wall -Wextra -Wpedantic)
if(SEALOAD_WARNINGS_AS_ERRORS)
  list(APPEND SEALOAD_WARNINGS -Werror)
endif()
if(SEALOAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Version and git commit, regenerated at every build so reports name the commit they came from.
add_custom_target(seaload_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/version_info.cpp
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version_info.cpp)

# One library per module (docs/architecture.md); dependencies point down the module table only.
function(seaload_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(seaload_${name} STATIC ${ARG_SOURCES})
  target_include_directories(seaload_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(seaload_${name} PRIVATE ${SEALOAD_WARNINGS})
  target_link_libraries(seaload_${name} PUBLIC ${ARG_DEPS})
endfunction()

seaload_module(core
  SOURCES src/core/errors.cpp src/core/files.cpp src/core/progress.cpp src/core/parse.cpp src/core/numerics.cpp src/core/csv.cpp
          ${CMAKE_BINARY_DIR}/generated/version_info.cpp
  DEPS Eigen3::Eigen fmt::fmt spdlog::spdlog PkgConfig::CRYPTO)
add_dependencies(seaload_core seaload_version_info)
seaload_module(mesh
  SOURCES src/mesh/mesh.cpp src/mesh/operations.cpp src/mesh/io_gdf.cpp src/mesh/io_nemoh.cpp
          src/mesh/io_stl.cpp src/mesh/io_vtk.cpp src/mesh/io.cpp src/mesh/revolution.cpp
          src/mesh/generators.cpp src/mesh/swath.cpp src/mesh/lid.cpp
  DEPS seaload_core)
seaload_module(green
  SOURCES src/green/rankine.cpp src/green/wave_term.cpp src/green/wave_table.cpp src/green/finite_depth.cpp src/green/translating_pulsating.cpp src/green/translating_pulsating_table.cpp
  DEPS seaload_core OpenMP::OpenMP_CXX)
# The translating-pulsating evaluator divides complex numbers in its inner loops: inline, with
# Fortran's range scaling and without C99's infinity and NaN recovery (libgcc's __divdc3 took a
# fifth of its time; every quotient there is finite).
set_source_files_properties(src/green/translating_pulsating.cpp PROPERTIES COMPILE_OPTIONS -fcx-fortran-rules)
seaload_module(hydrodb
  SOURCES src/hydrodb/hydrodb_netcdf.cpp src/hydrodb/hydrodb_csv.cpp src/hydrodb/hydrodb_wamit.cpp
  DEPS seaload_core PkgConfig::NETCDF)
seaload_module(bem
  SOURCES src/bem/solver.cpp src/bem/influence.cpp src/bem/dense_lu.cpp src/bem/mode_shapes.cpp src/bem/solver_surface.cpp src/bem/neumann_kelvin.cpp src/bem/surface_gradient.cpp
  DEPS seaload_green seaload_mesh seaload_hydrodb OpenMP::OpenMP_CXX PkgConfig::OPENBLAS)
seaload_module(structure
  SOURCES src/structure/calculix.cpp src/structure/calculix_files.cpp src/structure/mapping.cpp src/structure/modes_files.cpp src/structure/section_loads.cpp
  DEPS seaload_core)
seaload_module(hydrostatics
  SOURCES src/hydrostatics/hydrostatics.cpp src/hydrostatics/mass.cpp
  DEPS seaload_mesh)
seaload_module(response
  SOURCES src/response/motions.cpp src/response/sectional_loads.cpp src/response/forward_speed.cpp src/response/encounter_grid.cpp src/response/translating_pulsating_motions.cpp src/response/viscous.cpp
          src/response/flexible.cpp src/response/stress.cpp src/response/sea_state.cpp
          src/response/motion_model.cpp src/response/named_responses.cpp
  DEPS seaload_bem seaload_hydrodb seaload_hydrostatics)
seaload_module(environment
  SOURCES src/environment/spectrum.cpp src/environment/spreading.cpp src/environment/scatter.cpp
          src/environment/joint_model.cpp src/environment/contour.cpp src/environment/optimize.cpp
  DEPS seaload_core PkgConfig::NLOPT PkgConfig::TOMLPP)
seaload_module(stats
  SOURCES src/stats/transfer_function.cpp src/stats/short_term.cpp src/stats/long_term.cpp
  DEPS seaload_environment OpenMP::OpenMP_CXX)
seaload_module(design
  SOURCES src/design/short_term.cpp src/design/search.cpp src/design/contour_line.cpp src/design/operability.cpp src/design/design_wave.cpp
  DEPS seaload_stats PkgConfig::NLOPT)
seaload_module(report
  SOURCES src/report/plot.cpp src/report/report_dir.cpp src/report/page.cpp
  DEPS seaload_core PkgConfig::PLPLOT PkgConfig::PNG)
seaload_module(study
  SOURCES src/study/study.cpp src/study/schema.cpp src/study/settings.cpp src/study/runner.cpp src/study/results_json.cpp
          src/study/vessel_stage.cpp src/study/environment_stage.cpp src/study/structure_stage.cpp src/study/hydrodynamics_stage.cpp src/study/response_stage.cpp
          src/study/statistics_stage.cpp src/study/design_stage.cpp src/study/operability_stage.cpp src/study/search_stage.cpp src/study/checks_stage.cpp src/study/sweep_stage.cpp src/study/front_page.cpp src/study/result_path.cpp
  DEPS seaload_hydrostatics seaload_mesh seaload_bem seaload_hydrodb seaload_response seaload_stats seaload_design seaload_report seaload_structure PkgConfig::TOMLPP
       nlohmann_json::nlohmann_json)

add_executable(seaload src/cli/main.cpp src/cli/mesh_commands.cpp src/cli/hydrostatics_command.cpp src/cli/run_command.cpp
                       src/cli/environment_commands.cpp src/cli/longterm_command.cpp src/cli/solve_command.cpp
                       src/cli/export_command.cpp src/cli/modes_command.cpp)
target_include_directories(seaload PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(seaload PRIVATE ${SEALOAD_WARNINGS})
target_link_libraries(seaload PRIVATE seaload_study seaload_bem seaload_hydrodb seaload_structure nlohmann_json::nlohmann_json)
target_link_libraries(seaload PRIVATE CLI11::CLI11)

if(SEALOAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEALOAD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
