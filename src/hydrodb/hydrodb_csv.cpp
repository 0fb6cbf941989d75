#include <iomanip>
#include <ostream>

#include "seaload/core/files.hpp"
#include "seaload/hydrodb/hydrodb.hpp"

namespace seaload {

void write_radiation_csv(const std::filesystem::path& path, const HydroDatabase& db) {
  db.check(path.string());
  write_file_atomically(path, [&](std::ostream& os) {
    os << "omega,radiating_dof,influenced_dof,added_mass,radiation_damping\n" << std::setprecision(10);
    for (size_t f = 0; f < db.omega.size(); ++f)
      for (size_t j = 0; j < db.dofs.size(); ++j)
        for (size_t k = 0; k < db.dofs.size(); ++k)
          os << db.omega[f] << "," << db.dofs[j] << "," << db.dofs[k] << "," << db.added_mass[f](k, j) << ","
             << db.radiation_damping[f](k, j) << "\n";
  });
}

void write_excitation_csv(const std::filesystem::path& path, const HydroDatabase& db) {
  db.check(path.string());
  write_file_atomically(path, [&](std::ostream& os) {
    os << "omega,heading_deg,dof,froude_krylov_re,froude_krylov_im,diffraction_re,diffraction_im,excitation_re,excitation_im\n"
       << std::setprecision(10);
    for (size_t f = 0; f < db.omega.size(); ++f)
      for (size_t h = 0; h < db.wave_direction.size(); ++h)
        for (size_t k = 0; k < db.dofs.size(); ++k) {
          const Complex fk = db.froude_krylov[f](h, k), fd = db.diffraction[f](h, k), fx = fk + fd;
          os << db.omega[f] << "," << db.wave_direction[h] * 180 / pi << "," << db.dofs[k] << "," << fk.real() << "," << fk.imag()
             << "," << fd.real() << "," << fd.imag() << "," << fx.real() << "," << fx.imag() << "\n";
        }
  });
}

}  // namespace seaload
