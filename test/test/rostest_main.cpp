// The main() of every rostest gtest client: gtest, a ROS node named after the test binary, and a
// spinner so that subscriptions and service calls are served while the tests wait.
#include <gtest/gtest.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "gcp_test_client", ros::init_options::AnonymousName);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
