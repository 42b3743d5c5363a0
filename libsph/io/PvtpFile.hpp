#pragma once
// A parallel run's time directory, as ParaView reads it: each process writes its piece of each
// set, processor<N>/<time>/<set>.vtp (OpenFOAM's layout), and the master writes
// <time>/<set>.pvtp, VTK's parallel PolyData file, which names the pieces, so the series file
// points at <time>/<set>.pvtp and a parallel run opens exactly as a serial one.

#include "io/VtkParticleIO.hpp"

#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace sph {

/// processor<rank>: the directory of a process's pieces, in the case directory.
std::string processorDirectory(int rank);

/// Write <file> (a .pvtp) naming `pieces`, paths relative to the file's directory, whole or not
/// at all (io/AtomicFile.hpp). Its arrays are those writeVtp writes.
void writePvtp(const std::filesystem::path& file, const std::vector<std::string>& pieces);

/// The pieces a .pvtp names, as paths (its directory joined to each); InputError naming the
/// file when it is not one sphFoam can read.
std::vector<std::filesystem::path> pvtpPieces(const std::filesystem::path& file);

/// Every piece of a .pvtp, in piece order, with the time and last step they carry; InputError
/// naming the piece that cannot be read or lacks a field, or the .pvtp when its pieces hold no
/// points at all. `maxPoints` bounds them together. `keep`, when given: only the particles it
/// takes (readVtp's), each piece's others never copied (a parallel restart's process keeps its
/// share, or its subdomain's, never holding the whole set).
VtpParticles readPvtp(const std::filesystem::path& file,
                      double maxPoints = std::numeric_limits<double>::infinity(),
                      const KeepParticle& keep = {});

/// The files of a set at a written time: <dir>/<set>.vtp (a serial run's, or reconstructPar's),
/// or else the pieces <dir>/<set>.pvtp names, in piece order (pvtpPieces' InputError when it
/// is not one sphFoam can read).
std::vector<std::filesystem::path> timeDirectorySetFiles(const std::filesystem::path& dir,
                                                         const std::string& set);

/// A set's particles at a written time: <dir>/<set>.vtp (a serial run's, or reconstructPar's),
/// or else every piece of <dir>/<set>.pvtp (a parallel run's, of any number of processes), in
/// piece order. InputError naming the file that cannot be read. `keep`: as readPvtp's (VTK
/// reads a serial .vtp whole, then the kept particles are copied from it).
VtpParticles readTimeDirectorySet(const std::filesystem::path& dir, const std::string& set,
                                  double maxPoints = std::numeric_limits<double>::infinity(),
                                  const KeepParticle& keep = {});

} // namespace sph
