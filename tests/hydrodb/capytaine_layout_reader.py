#!/usr/bin/env python3
"""Reads a hydrodynamic database as a Capytaine or WEC-Sim user does: xarray on the NetCDF file and
Capytaine's documented conventions (capytaine.io.xarray: coordinates rho, g, water_depth,
forward_speed, body_name, freq, period, wavenumber, wavelength; dofs Surge ... Yaw; complex values
as re + 1j * im along 'complex'; time factor exp(-i omega t); wave directions increasing). Prints
the added mass, damping and excitation force as JSON, converted to exp(+i omega t) (conjugated), for
the C++ test to compare with what seaload wrote. Exits non-zero when a convention does not hold."""
import json
import sys

import numpy as np
import xarray as xr

ds = xr.open_dataset(sys.argv[1])
for name in ["rho", "g", "water_depth", "forward_speed", "body_name", "freq", "period", "wavenumber", "wavelength"]:
    if name not in ds.coords:
        sys.exit(f"{name} is not a coordinate")
if "-i" not in ds.attrs.get("time_convention", ""):
    sys.exit("time_convention is not exp(-i omega t)")
if not np.all(np.diff(ds["wave_direction"].values) > 0):
    sys.exit("wave_direction does not increase")
if float(ds["forward_speed"]) != 0.0:
    sys.exit("forward_speed is not zero")
dofs = [str(d) for d in ds["radiating_dof"].values]
heave = ds["added_mass"].sel(radiating_dof="Heave", influenced_dof="Heave")  # what users write
excitation = ds["excitation_force"].sel(complex="re") + 1j * ds["excitation_force"].sel(complex="im")
excitation = np.conj(excitation.transpose("omega", "wave_direction", "influenced_dof").values)  # to exp(+i omega t)
json.dump(
    {
        "dofs": dofs,
        "rho": float(ds["rho"]),
        "g": float(ds["g"]),
        "water_depth": float(ds["water_depth"]),
        "omega": ds["omega"].values.tolist(),
        "freq": ds["freq"].values.tolist(),
        "wave_direction": ds["wave_direction"].values.tolist(),
        "heave_added_mass": heave.values.tolist(),
        # [omega][radiating][influenced]
        "added_mass": ds["added_mass"].transpose("omega", "radiating_dof", "influenced_dof").values.tolist(),
        "radiation_damping": ds["radiation_damping"].transpose("omega", "radiating_dof", "influenced_dof").values.tolist(),
        "excitation_re": excitation.real.tolist(),
        "excitation_im": excitation.imag.tolist(),
    },
    sys.stdout,
)
