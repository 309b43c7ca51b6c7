#include "server/cli/vtk_writer.hpp"

#include <cstdio>
#include <fstream>

namespace repose::cli {
namespace {

void vectors(std::ofstream& out, const char* name, const std::vector<engine::Vec3>& v) {
  out << "<DataArray type=\"Float64\" Name=\"" << name
      << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& x : v) out << x.x << ' ' << x.y << ' ' << x.z << '\n';
  out << "</DataArray>\n";
}

}  // namespace

bool VtkWriter::write(const engine::ParticleSnapshot& snap) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%05zu.vtp", files_.size());
  std::ofstream out(dir_ + "/" + name);
  if (!out) return false;
  out.precision(9);
  const std::size_t n = snap.position_m->size();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\""
      << n
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out << "<Points>\n";
  vectors(out, "position_m", *snap.position_m);
  out << "</Points>\n<PointData Scalars=\"radius_m\" Vectors=\"velocity_m_s\">\n";
  out << "<DataArray type=\"Float64\" Name=\"radius_m\" format=\"ascii\">\n";
  for (double r : *snap.radius_m) out << r << '\n';
  out << "</DataArray>\n";
  vectors(out, "velocity_m_s", *snap.velocity_m_s);
  vectors(out, "angular_velocity_rad_s", *snap.angular_velocity_rad_s);
  out << "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out) return false;
  files_.emplace_back(snap.time_s, name);
  return true;
}

bool VtkWriter::finish() const {
  std::ofstream out(dir_ + "/particles.pvd");
  if (!out) return false;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : files_)
    out << "<DataSet timestep=\"" << t << "\" file=\"" << file << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
  return static_cast<bool>(out);
}

}  // namespace repose::cli
