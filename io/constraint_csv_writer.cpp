#include "io/constraint_csv_writer.hpp"

#include <cstdio>
#include <string>

#include "io/csv_field.hpp"

namespace stillpoint {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string triple(const Eigen::Vector3d& v, bool present) {
  if (!present) {
    return ",,";
  }
  return number(v.x()) + "," + number(v.y()) + "," + number(v.z());
}

}  // namespace

void write_constraints_csv(std::ostream& out, const Take& take,
                           const std::vector<Constraint>& constraints) {
  out << "object,reference,kind,start,end,start_time,end_time,duration,point_x,point_y,point_z,"
         "direction_x,direction_y,direction_z,local_point_x,local_point_y,local_point_z,"
         "local_direction_x,local_direction_y,local_direction_z,max_drift,interpolated_frames\n";
  for (const Constraint& c : constraints) {
    const bool line = c.kind == ConstraintKind::line;
    out << csv_field(take.objects[c.object].name) << ','
        << csv_field(reference_name(take, c.reference)) << ',' << kind_name(c.kind) << ','
        << c.start << ',' << c.end << ',' << number(static_cast<double>(c.start) / take.fps) << ','
        << number(static_cast<double>(c.end) / take.fps) << ','
        << number(static_cast<double>(c.end - c.start) / take.fps) << ',' << triple(c.point, true)
        << ',' << triple(c.direction, line) << ',' << triple(c.local_point, true) << ','
        << triple(c.local_direction, line) << ',' << number(c.max_drift) << ','
        << interpolated_frames(take, c) << '\n';
  }
}

}  // namespace stillpoint
