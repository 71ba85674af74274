// The embedded Python interpreter the omni_nav move_base plugins call into.
//
// One interpreter per process (move_base may load both plugins), started on the
// first plugin's initialize(); the GIL is then released, and every call from a
// move_base thread takes it with a Gil guard.  The Python side is omni_nav.core,
// found on PYTHONPATH as the devel or install space's setup.bash sets it.
#pragma once

#include <pybind11/embed.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <ros/node_handle.h>

#include <string>

namespace omni_nav
{
namespace py = pybind11;

/// Start the interpreter once per process and release the GIL.
void ensurePython();

/// Held while Python objects are touched.
using Gil = py::gil_scoped_acquire;

/// Every parameter under ``nh``'s namespace as a Python dict (names as on the server).
py::dict paramsAsDict(const ros::NodeHandle& nh);

/// The text of the Python exception being handled (type, message).
std::string pythonError(const py::error_already_set& err);

}  // namespace omni_nav
