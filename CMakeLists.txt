cmake_minimum_required(VERSION 3.0.2)
project(omni_nav)

find_package(catkin REQUIRED COMPONENTS dynamic_reconfigure rospy)

catkin_python_setup()

generate_dynamic_reconfigure_options(
  cfg/PositionController.cfg
  cfg/SpatialHorizon.cfg
)

catkin_package(
  CATKIN_DEPENDS dynamic_reconfigure rospy
)

catkin_install_python(PROGRAMS
  scripts/estimate_model
  scripts/global_planner
  scripts/identification_run
  scripts/local_costmap
  scripts/map_server
  scripts/mocap_tf
  scripts/pid_controller
  scripts/run_scenarios
  scripts/simulator
  scripts/spatial_horizon
  scripts/step_report
  scripts/step_experiment
  scripts/tune_pid
  scripts/vesc_driver
  scripts/vfh
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

install(DIRECTORY cfg launch maps rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB OMNI_NAV_ROSTESTS ${PROJECT_SOURCE_DIR}/test/ros/*.test)
  foreach(T ${OMNI_NAV_ROSTESTS})
    add_rostest(${T})
  endforeach()
endif()
