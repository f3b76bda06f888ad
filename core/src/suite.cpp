#include "auv/suite.hpp"

#include <stdexcept>

namespace auv {

double MetricByName(const Metrics& m, const std::string& name) {
  if (name == "e_l") return m.e_l;
  if (name == "e_b") return m.e_b;
  if (name == "E_2") return m.E_2;
  if (name == "L2_tau1") return m.L2_tau1;
  if (name == "L2_tau23") return m.L2_tau23;
  if (name == "max_error") return m.max_error;
  if (name == "final_error") return m.final_error;
  if (name == "settling_time") return m.settling_time;
  throw std::out_of_range("unknown metric '" + name + "'");
}

double PaperByName(const PaperRow& r, const std::string& name) {
  if (name == "e_l") return r.e_l;
  if (name == "e_b") return r.e_b;
  if (name == "E_2") return r.E_2;
  if (name == "L2_tau1") return r.L2_tau1;
  if (name == "L2_tau23") return r.L2_tau23;
  throw std::out_of_range("unknown paper metric '" + name + "'");
}

}  // namespace auv
