#include "learning/joint_distance.hpp"

#include <cmath>

namespace arplan::learning {

std::vector<JointDistanceRow> joint_distance_experiment(const Gsm& left, const Gsm& right,
                                                        const JointDistanceRequest& rq) {
  std::vector<double> distances = rq.distances;
  if (distances.empty()) {
    for (int cm = 20; cm <= 60; cm += 5) distances.push_back(cm / 100.0);
  }
  const TableEdgeFrame edge = front_edge_frame(rq.table);
  std::vector<JointDistanceRow> rows;
  for (double d : distances) {
    JointDistanceRow row;
    row.distance = d;
    row.cup_1 = edge.to_world(rq.midpoint_local - Eigen::Vector2d(d / 2, 0));
    row.cup_2 = edge.to_world(rq.midpoint_local + Eigen::Vector2d(d / 2, 0));
    std::vector<Arplace> maps;  // cup 1 left, cup 1 right, cup 2 left, cup 2 right
    for (const Eigen::Vector2d& cup : {row.cup_1, row.cup_2}) {
      for (const Gsm* gsm : {&left, &right}) {
        ArplaceRequest a;
        a.object.mean = cup;
        a.object.covariance = Eigen::Matrix2d::Identity() * rq.cup_sigma * rq.cup_sigma;
        a.table = rq.table;
        a.robot = rq.robot;
        a.samples = rq.samples;
        a.seed = rq.seed;
        maps.push_back(compute_arplace(*gsm, a));
      }
    }
    const JointPlace joint =
        merge_objects({{&maps[0].map, &maps[1].map}, {&maps[2].map, &maps[3].map}});
    row.best = joint.map.argmax();
    row.heading = joint.map.heading;
    row.arms = joint.arms;
    rows.push_back(row);
  }
  return rows;
}

double joint_distance_cut_off(const std::vector<JointDistanceRow>& rows, double threshold) {
  double cut = -1;
  for (const JointDistanceRow& r : rows) {
    if (r.best.probability > threshold) cut = std::max(cut, r.distance);
  }
  return cut;
}

}  // namespace arplan::learning
