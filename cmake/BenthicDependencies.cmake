# Every dependency named in docs/architecture.md, found once here (tools/setup.sh installs them).
# All are REQUIRED: a missing one stops the configure step with CMake's message naming it.

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d flann)
find_package(Ceres 2.1 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
# CGAL ships a FindOpenMesh.cmake that would shadow OpenMesh's own config file.
find_package(OpenMesh CONFIG REQUIRED)
find_package(OpenImageIO 2.4 CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
# Header-only: Boost.PropertyTree's XML parser checks calibration files before OpenCV reads them.
find_package(Boost 1.74 REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(Open3D CONFIG REQUIRED)
if(Open3D_VERSION VERSION_LESS 0.16)
  message(FATAL_ERROR "Open3D ${Open3D_VERSION} found; benthic needs 0.16 or newer")
endif()

# FLANN has no CMake config file in Debian: use pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FLANN REQUIRED IMPORTED_TARGET flann>=1.9)
# Boykov-Kolmogorov max-flow (libmaxflow-dev) has no CMake config either.
pkg_check_modules(MAXFLOW REQUIRED IMPORTED_TARGET maxflow)

if(BENTHIC_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()

# The real COLMAP program: a client of the project format in tests, a peer in benchmarks.
find_program(BENTHIC_COLMAP_EXECUTABLE colmap)
if(NOT BENTHIC_COLMAP_EXECUTABLE)
  message(WARNING "colmap not found: the COLMAP compatibility tests will be skipped "
                  "(tools/setup.sh installs it)")
endif()
