// planner_timing: the C++ planners of ros-planning/navigation (GlobalPlanner, navfn), timed
// in process on a cost grid from a file, so bench/bench_compute.py can put them beside
// omni_nav's A* in one run (issue 16).  Built only where those packages are found.
//
//   planner_timing COSTS ROWS COLS RESOLUTION START_ROW START_COL GOAL_ROW GOAL_COL REPEATS
//
// COSTS: ROWS x COLS costmap_2d costs (uint8, row-major, row 0 at y = 0).  Each planner runs
// with its defaults (GlobalPlanner also without publishing its potential); prints one JSON
// line per planner: name, times [ms] of each make_plan, poses and length of the last plan.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <costmap_2d/costmap_2d.h>
#include <geometry_msgs/PoseStamped.h>
#include <global_planner/planner_core.h>
#include <navfn/navfn_ros.h>
#include <ros/ros.h>

namespace
{
geometry_msgs::PoseStamped cellPose(const costmap_2d::Costmap2D& map, unsigned row, unsigned col)
{
  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = "map";
  map.mapToWorld(col, row, pose.pose.position.x, pose.pose.position.y);
  pose.pose.orientation.w = 1.0;
  return pose;
}

template <class Planner>
void timePlanner(const std::string& label, Planner& planner, const costmap_2d::Costmap2D& pristine,
                 costmap_2d::Costmap2D& map, const geometry_msgs::PoseStamped& start,
                 const geometry_msgs::PoseStamped& goal, int repeats)
{
  std::vector<double> times;
  std::vector<geometry_msgs::PoseStamped> plan;
  for (int k = 0; k < repeats; ++k)
  {
    map = pristine;  // makePlan marks the map's outline and the start cell
    plan.clear();
    auto t0 = std::chrono::steady_clock::now();
    bool ok = planner.makePlan(start, goal, plan);
    auto t1 = std::chrono::steady_clock::now();
    if (!ok)
      plan.clear();
    times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  double length = 0.0;
  for (size_t i = 1; i < plan.size(); ++i)
    length += std::hypot(plan[i].pose.position.x - plan[i - 1].pose.position.x,
                         plan[i].pose.position.y - plan[i - 1].pose.position.y);
  std::ostringstream out;
  out << "{\"planner\": \"" << label << "\", \"times_ms\": [";
  for (size_t i = 0; i < times.size(); ++i)
    out << (i ? ", " : "") << times[i];
  out << "], \"poses\": " << plan.size() << ", \"length_m\": " << length << "}";
  std::cout << out.str() << std::endl;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "planner_timing", ros::init_options::AnonymousName | ros::init_options::NoRosout);
  if (argc != 10)
  {
    std::cerr << "usage: planner_timing COSTS ROWS COLS RESOLUTION START_ROW START_COL GOAL_ROW GOAL_COL REPEATS"
              << std::endl;
    return 2;
  }
  const unsigned rows = std::stoul(argv[2]), cols = std::stoul(argv[3]);
  const double resolution = std::stod(argv[4]);
  const unsigned sr = std::stoul(argv[5]), sc = std::stoul(argv[6]), gr = std::stoul(argv[7]),
                 gc = std::stoul(argv[8]);
  const int repeats = std::stoi(argv[9]);
  std::ifstream file(argv[1], std::ios::binary);
  std::vector<unsigned char> costs((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (costs.size() != static_cast<size_t>(rows) * cols)
  {
    std::cerr << "planner_timing: " << argv[1] << " holds " << costs.size() << " bytes, not " << rows << " x "
              << cols << std::endl;
    return 2;
  }
  costmap_2d::Costmap2D pristine(cols, rows, resolution, 0.0, 0.0);
  for (unsigned r = 0; r < rows; ++r)
    for (unsigned c = 0; c < cols; ++c)
      pristine.setCost(c, r, costs[static_cast<size_t>(r) * cols + c]);
  costmap_2d::Costmap2D map(pristine);
  const geometry_msgs::PoseStamped start = cellPose(map, sr, sc), goal = cellPose(map, gr, gc);

  ros::NodeHandle("~/GlobalPlanner").setParam("publish_potential", true);
  ros::NodeHandle("~/GlobalPlannerQuiet").setParam("publish_potential", false);
  {
    global_planner::GlobalPlanner planner("GlobalPlanner", &map, "map");
    timePlanner("GlobalPlanner", planner, pristine, map, start, goal, repeats);
  }
  {
    global_planner::GlobalPlanner planner("GlobalPlannerQuiet", &map, "map");
    timePlanner("GlobalPlanner, no potential published", planner, pristine, map, start, goal, repeats);
  }
  {
    navfn::NavfnROS planner("NavfnROS", &map, "map");
    timePlanner("navfn", planner, pristine, map, start, goal, repeats);
  }
  return 0;
}
