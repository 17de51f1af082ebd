# Every third-party dependency is a Debian package; see docs/architecture.md for what each is for.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(box2d REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ompl REQUIRED)

# OMPL 1.5 exports variables only; wrap them in an imported target.
if(NOT TARGET clutterplan_deps::ompl)
  add_library(clutterplan_deps::ompl INTERFACE IMPORTED)
  set_target_properties(clutterplan_deps::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
