#include "simulation/TimeLoop.hpp"

#include "core/Error.hpp"
#include "core/TimeName.hpp"
#include "io/AtomicFile.hpp"
#include "io/Log.hpp"
#include "io/PvtpFile.hpp"
#include "io/StopSignals.hpp"
#include "io/VtkParticleIO.hpp"
#include "time/TimeStep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <omp.h>
#include <optional>
#include <set>
#include <sstream>
#include <string>

namespace sph {

namespace fs = std::filesystem;

std::string incompleteBecause(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return file.filename().string() + " is missing";
    const auto size = fs::file_size(file, ec);
    if (ec || size == 0) return file.filename().string() + " is empty";
    std::ifstream in(file, std::ios::binary);
    const std::string closing = "</VTKFile>";
    const std::streamoff tail = std::min<std::streamoff>(static_cast<std::streamoff>(size), 32);
    in.seekg(-tail, std::ios::end);
    std::string end(static_cast<std::size_t>(tail), '\0');
    in.read(end.data(), tail);
    if (!in || end.find(closing) == std::string::npos)
        return file.filename().string() + " is cut short (no closing </VTKFile>)";
    return "";
}

namespace {
std::vector<std::string> setNames(const Simulation& sim) {
    std::vector<std::string> names;
    for (const auto& s : sim.sets()) names.push_back(s.name());
    return names;
}

/// Why a set at a written time is not whole: its .vtp, or else its .pvtp and every piece it
/// names.
std::string setIncompleteBecause(const fs::path& dir, const std::string& set) {
    std::error_code ec;
    const fs::path pvtp = dir / (set + ".pvtp");
    if (fs::exists(dir / (set + ".vtp"), ec) || !fs::exists(pvtp, ec))
        return incompleteBecause(dir / (set + ".vtp"));
    if (std::string why = incompleteBecause(pvtp); !why.empty()) return why;
    try {
        for (const fs::path& piece : pvtpPieces(pvtp))
            if (std::string why = incompleteBecause(piece); !why.empty())
                return piece.lexically_relative(dir.parent_path()).string() + ": " + why;
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
} // namespace

fs::path seriesFilePath(const fs::path& caseDir) {
    const fs::path abs = fs::absolute(caseDir).lexically_normal();
    std::string name = abs.filename().string();
    if (name.empty()) name = abs.parent_path().filename().string();
    return caseDir / (name + ".pvd");
}

bool parseTimeSelection(const std::string& text, TimeSelection& out) {
    const auto number = [](const std::string& s, double& v) {
        char* end = nullptr;
        v = std::strtod(s.c_str(), &end);
        return !s.empty() && *end == '\0' && std::isfinite(v);
    };
    out.text = text;
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos) {
        double t = 0.0;
        if (!number(text, t)) return false;
        // A directory's name is the time rounded to timePrecision digits: match it, not more.
        out.from = t - 1e-12 * std::max(1.0, std::abs(t));
        out.to = t + 1e-12 * std::max(1.0, std::abs(t));
        return true;
    }
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    return (a.empty() || number(a, out.from)) && (b.empty() || number(b, out.to)) &&
           !(a.empty() && b.empty());
}

std::vector<std::pair<double, std::string>>
listTimeDirectories(const fs::path& caseDir, const std::vector<std::string>& sets,
                    std::vector<std::string>* skipped) {
    std::vector<std::pair<double, std::string>> times;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(caseDir, ec)) {
        if (!entry.is_directory()) continue;
        const std::string name = entry.path().filename().string();
        const std::optional<double> time = timeOfName(name);
        if (!time) continue;
        const double t = *time;
        std::string why;
        for (const std::string& s : sets)
            if (why.empty()) why = setIncompleteBecause(entry.path(), s);
        if (why.empty())
            times.emplace_back(t, name);
        else if (skipped)
            skipped->push_back(name + ": " + why);
    }
    std::sort(times.begin(), times.end());
    return times;
}

std::size_t removeStaleTemporaryFiles(const fs::path& caseDir) {
    std::size_t removed = 0;
    std::error_code ec;
    auto removeIn = [&](const fs::path& dir, const std::string& ending) {
        std::error_code e;
        for (const auto& entry : fs::directory_iterator(dir, e)) {
            const std::string name = entry.path().filename().string();
            if (entry.is_regular_file(e) && name.ends_with(ending) && fs::remove(entry.path(), e))
                ++removed;
        }
    };
    const std::string tmp = temporarySuffix;
    removeIn(caseDir, ".pvd" + tmp);
    // In the time directories of the case and of each processor<N> (a parallel run's pieces).
    const auto removeInTimes = [&](const fs::path& dir) {
        std::error_code e;
        for (const auto& entry : fs::directory_iterator(dir, e)) {
            const std::string name = entry.path().filename().string();
            if (entry.is_directory() && timeOfName(name)) {
                removeIn(entry.path(), ".vtp" + tmp);
                removeIn(entry.path(), ".pvtp" + tmp);
            }
        }
    };
    removeInTimes(caseDir);
    for (const auto& entry : fs::directory_iterator(caseDir, ec))
        if (entry.is_directory() && entry.path().filename().string().starts_with("processor"))
            removeInTimes(entry.path());
    return removed;
}

TimeLoop::TimeLoop(Simulation& sim, std::ostream& log)
    : sim_(sim), log_(log), control_(sim.config().control), caseDir_(sim.config().caseDir),
      series_(seriesFilePath(caseDir_), setNames(sim)), startTime_(control_.startTime) {
    // What a run killed in mid-write left (io/AtomicFile.hpp): never a file anything lists.
    // The master removes them, before any process writes.
    if (sim_.communicator().master())
        if (const std::size_t stale = removeStaleTemporaryFiles(caseDir_))
            log_ << "--> removed " << stale << " temporary file(s) a killed run left\n";
    sim_.communicator().barrier();
    if (control_.startFrom == StartFrom::latestTime) restoreLatestTime();
    std::error_code ec;
    controlDictTime_ = fs::last_write_time(caseDir_ / "system" / "controlDict.yaml", ec);
}

void TimeLoop::rereadControlDict() {
    const fs::path file = caseDir_ / "system" / "controlDict.yaml";
    std::error_code ec;
    const auto stamp = fs::last_write_time(file, ec);
    if (ec || stamp == controlDictTime_) return;
    controlDictTime_ = stamp;
    try {
        const ControlDict changed = readControlDict(file, sim_.config().particles.dimension);
        const double endTime = std::max(changed.endTime, sim_.time());
        if (changed.stopAt != control_.stopAt || endTime != control_.endTime) {
            static const char* const stopAtNames[] = {"endTime", "writeNow", "noWriteNow",
                                                      "nextWrite"};
            log_ << "--> " << file.string() << " changed at time " << sim_.time() << ": endTime "
                 << endTime;
            if (endTime != control_.endTime) log_ << " (was " << control_.endTime << ")";
            if (endTime != changed.endTime)
                log_ << " (" << changed.endTime << " is past: the run stops now)";
            log_ << ", stopAt " << stopAtNames[static_cast<int>(changed.stopAt)];
            if (changed.stopAt != control_.stopAt)
                log_ << " (was " << stopAtNames[static_cast<int>(control_.stopAt)] << ")";
            log_ << "\n";
        }
        control_.stopAt = changed.stopAt;
        control_.endTime = endTime;
    } catch (const InputError& e) {
        log_ << "--> Warning: " << e.what() << "; the run goes on with the settings it had\n";
    }
}

namespace {
/// The time directories must be of this case's sets: a set renamed (or removed, or added) in
/// 0/particles.yaml since they were written leaves every one of them incomplete by the new
/// names, and a restart would start from startTime over them, leaving the old sets' files
/// beside the new. InputError naming the sets when a time directory holds some of the case's
/// sets but not all, or (after time 0) none of them, and a particle file (<set>.vtp or <set>.pvtp)
/// of a set the case does not have, or when two or more hold every set of the case but one and
/// not that one (a killed run leaves at most one time directory without some of its sets: the
/// one it was writing).
void requireTheCasesSets(const fs::path& caseDir, const std::vector<std::string>& sets) {
    std::map<std::string, std::vector<std::string>> foreign; // set -> time directories
    std::map<std::string, int> lacking;                      // set -> directories without it
    std::string lastForeignTime;
    double lastForeign = -1.0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(caseDir, ec)) {
        const std::string name = entry.path().filename().string();
        const std::optional<double> time = timeOfName(name);
        if (!time || !entry.is_directory(ec)) continue;
        std::set<std::string> held;
        for (const auto& f : fs::directory_iterator(entry.path(), ec)) {
            const fs::path file = f.path().filename();
            if (!f.is_regular_file(ec) ||
                (file.extension() != ".vtp" && file.extension() != ".pvtp"))
                continue;
            held.insert(file.stem().string());
        }
        if (held.empty()) continue;
        std::vector<std::string> missing;
        for (const std::string& s : sets)
            if (!held.count(s)) missing.push_back(s);
        // Another set's files where one of the case's is missing and another is there, or in a
        // time after 0 that holds none of them (an earlier run's, every set renamed). Beside a
        // whole time of the case's sets, or in 0/ holding none of them, they are something
        // else: a removed set, a particle file placed in 0/ before the first run.
        if (!missing.empty() && (missing.size() < sets.size() || *time > 0.0))
            for (const std::string& h : held)
                if (std::find(sets.begin(), sets.end(), h) == sets.end()) {
                    foreign[h].push_back(name);
                    if (*time > lastForeign) {
                        lastForeign = *time;
                        lastForeignTime = name;
                    }
                }
        if (missing.size() == 1) ++lacking[missing.front()];
    }
    const auto quoted = [](const std::vector<std::string>& names) {
        std::string out;
        for (std::size_t k = 0; k < names.size() && k < 3; ++k)
            out += (k ? ", '" : "'") + names[k] + "'";
        if (names.size() > 3) out += " and " + std::to_string(names.size() - 3) + " more";
        return out;
    };
    const std::string caseSets = quoted(sets);
    const std::string advice =
        ": were sets renamed in 0/particles.yaml? Rename the files to the new names, or move the "
        "time directories away (or set startFrom: startTime to start anew over them)";
    if (!foreign.empty()) {
        std::vector<std::string> names;
        for (const auto& [set, times] : foreign) names.push_back(set);
        std::vector<std::string> times = foreign.begin()->second;
        std::sort(times.begin(), times.end(), [](const std::string& a, const std::string& b) {
            return *timeOfName(a) < *timeOfName(b);
        });
        throw InputError((caseDir / lastForeignTime).string(), 0, "",
                         "startFrom latestTime: the time directories hold the particle files of " +
                             quoted(names) + " (" + names.front() + " in time " + quoted(times) +
                             "), " + (names.size() == 1 ? "which is not a set" : "not sets") +
                             " of this case (its sets: " + caseSets + ")" + advice);
    }
    for (const auto& [set, count] : lacking)
        if (count >= 2)
            throw InputError(caseDir.string(), 0, "",
                             "startFrom latestTime: " + std::to_string(count) +
                                 " time directories hold every set of this case but '" + set +
                                 "' (its sets: " + caseSets + ")" + advice);
}
} // namespace

void TimeLoop::restoreLatestTime() {
    requireTheCasesSets(caseDir_, setNames(sim_));
    // The newest time directory whose every file reads back whole; the ones after it are
    // skipped, each with its reason, and left on disk for the run to overwrite.
    std::vector<std::string> skipped;
    const auto times = listTimeDirectories(caseDir_, setNames(sim_), &skipped);
    for (const std::string& why : skipped)
        log_ << "--> startFrom latestTime: skipping time directory " << why << "\n";
    for (auto it = times.rbegin(); it != times.rend(); ++it) {
        const std::string& name = it->second;
        double exactTime = 0.0;
        try {
            exactTime = restoreTimeDirectory(name, it->first);
        } catch (const InputError& e) {
            log_ << "--> startFrom latestTime: skipping time directory " << name << ": " << e.what()
                 << "\n";
            continue;
        }
        startTime_ = exactTime;
        restarted_ = true;
        restartName_ = name;
        lastWrittenName_ = name;
        log_ << "--> startFrom latestTime: restarting from time " << name << "\n"
             << "--> steps to that time: " << timeIndex_ << "\n";
        return;
    }
    log_ << "--> startFrom latestTime: no complete time directory written yet, starting from "
         << startTime_ << "\n";
}

namespace {
/// What a restart file must hold to be this case's set: finite positions, velocities and
/// densities, densities and masses above 0, the case's particle mass (to 5 %: a run at another
/// spacing has another; runs before the mass became rho0 dp^d differ by 0.3-3.8 %), ids among those
/// the case gave the set at t = 0 (`ids`), each once: `seen`, by id - mine.first, for the ids of
/// `mine` (the share this process keeps: ids outside it but in the set's are not given it).
/// InputError naming the file, the particle and what is wrong.
void checkRestartedSet(const VtpParticles& in, const fs::path& file, const ParticleSet& set,
                       Simulation::IdRange ids, Simulation::IdRange mine, double mass,
                       std::vector<char>& seen) {
    const auto fail = [&](std::size_t i, const std::string& what) {
        throw InputError(file.string(), 0, "",
                         "particle " + std::to_string(i) + " (id " + std::to_string(in.id[i]) +
                             ") " + what);
    };
    for (std::size_t i = 0; i < in.points.size(); ++i) {
        const std::int64_t id = in.id[i];
        if (id < ids.first || id >= ids.first + ids.count)
            throw InputError(file.string(), 0, "",
                             "particle " + std::to_string(i) + " has id " + std::to_string(id) +
                                 ", not one of set '" + set.name() + "' (" +
                                 std::to_string(ids.first) + " to " +
                                 std::to_string(ids.first + ids.count - 1) +
                                 "): the file is another set's, or another case's");
        if (seen[static_cast<std::size_t>(id - mine.first)]++)
            fail(i, "has the id of another particle of this time: ids must be unique");
        if (!in.points[i].allFinite() || !in.velocity[i].allFinite())
            fail(i, "has a position or velocity that is not a finite number");
        if (!(std::isfinite(in.density[i]) && in.density[i] > 0.0))
            fail(i, "has the density " + numberText(in.density[i]) + ": it must be above 0");
        if (!(std::isfinite(in.mass[i]) && in.mass[i] > 0.0))
            fail(i, "has the mass " + numberText(in.mass[i]) + ": it must be above 0");
        if (std::abs(in.mass[i] / mass - 1.0) > 0.05)
            fail(i, "has the mass " + numberText(in.mass[i]) + " kg, and this case's particles " +
                        numberText(mass) +
                        " kg: the file is from a run at another spacing or density");
    }
}

/// `what()`, whose InputError may be raised on some processes only (a parallel restart's checks
/// of each process's share): raised on every process, the lowest rank's.
template <class Fn> void inputErrorsTogether(const Communicator& comm, Fn&& what) {
    if (!comm.parallel()) return what();
    std::optional<std::string> failed;
    try {
        what();
    } catch (const InputError& e) {
        failed = e.file() + '\n' + e.message();
    }
    if (const auto e = comm.firstError(failed)) {
        const std::size_t cut = e->find('\n');
        throw InputError(e->substr(0, cut), 0, "", e->substr(cut + 1));
    }
}
} // namespace

double TimeLoop::restoreTimeDirectory(const std::string& name, double nameTime) {
    double exactTime = nameTime;
    double previousDeltaT = control_.deltaT;
    std::int64_t timeIndex = -1;
    std::vector<ParticleSet> restored;
    const Communicator& comm = sim_.communicator();
    for (std::size_t q = 0; q < sim_.sets().size(); ++q) {
        const ParticleSet& s = sim_.sets()[q];
        // Every process reads the whole time (a serial run's .vtp, or all the pieces of a
        // parallel one, of any number of processes, a piece at a time) and keeps its share of
        // the set's ids (Simulation::shareOf; then Simulation::restart sends each particle to
        // its owner), and the particles of no id of the set's, to name them.
        const Simulation::IdRange ids = sim_.initialIds()[q], mine = sim_.shareOf(ids);
        const auto keep = [&](std::int64_t id) {
            return (id >= mine.first && id < mine.first + mine.count) || id < ids.first ||
                   id >= ids.first + ids.count;
        };
        const fs::path file = caseDir_ / name / (s.name() + ".vtp");
        VtpParticles in;
        inputErrorsTogether(comm, [&] {
            in = readTimeDirectorySet(caseDir_ / name, s.name(),
                                      std::numeric_limits<double>::infinity(), keep);
            if (in.hasTime && !(std::isfinite(in.time) && in.time >= 0.0))
                throw InputError(file.string(), 0, "",
                                 "its TimeValue " + numberText(in.time) +
                                     " is not a time (a finite number, 0 or more)");
            if (in.velocity.size() != in.points.size() || in.density.size() != in.points.size() ||
                in.mass.size() != in.points.size() || in.id.size() != in.points.size())
                throw InputError(file.string(), 0, "",
                                 "the file lacks velocity, density, mass or id");
            std::vector<char> seen(static_cast<std::size_t>(mine.count), 0);
            checkRestartedSet(in, file, s, ids, mine, sim_.particleMass(), seen);
        });
        // A wall set, all of its particles.
        const std::int64_t n = comm.sum(static_cast<std::int64_t>(in.points.size()));
        if (s.isWall() && n != ids.count)
            throw InputError(file.string(), 0, "",
                             "wall set '" + s.name() + "' has " + std::to_string(n) +
                                 " particles, and the case " + std::to_string(ids.count) +
                                 ": the file is another case's");
        if (in.deltaT > 0.0 && std::isfinite(in.deltaT)) previousDeltaT = in.deltaT;
        if (in.hasTime) exactTime = in.time; // the directory's name is rounded
        timeIndex = std::max(timeIndex, in.timeIndex);
        ParticleSet& r = restored.emplace_back(s.name(), s.kind());
        r.reserve(in.points.size());
        for (std::size_t i = 0; i < in.points.size(); ++i)
            r.add(in.points[i], in.velocity[i], in.mass[i], in.density[i], in.id[i]);
    }
    if (!sim_.bodies().empty()) { // the rigid bodies' state, which the walls' particles follow
        const fs::path file = caseDir_ / name / FloatingBodies::fileName;
        if (!fs::exists(file))
            throw InputError(file.string(), 0, "",
                             "missing: the case has rigid bodies, whose state a restart reads "
                             "from this file of the time directory");
        sim_.restoreBodies(file);
    }
    sim_.restart(std::move(restored), exactTime, previousDeltaT);
    timeIndex_ = std::max<std::int64_t>(timeIndex, 0); // files written before it: from 0
    return exactTime;
}

std::size_t TimeLoop::postProcess(const TimeSelection& selection) {
    std::vector<std::string> skipped;
    auto times = listTimeDirectories(caseDir_, setNames(sim_), &skipped);
    for (const std::string& why : skipped)
        log_ << "--> -postProcess: skipping time directory " << why << "\n";
    const std::string latest = times.empty() ? "" : times.back().second;
    std::erase_if(times, [&](const auto& t) {
        return (selection.latestOnly && t.second != latest) || t.first < selection.from ||
               t.first > selection.to;
    });
    if (times.empty()) {
        // -time 99: an error naming the times there are, not "nothing selected" and exit 0.
        if (selection.given()) {
            std::string list;
            for (const auto& t : listTimeDirectories(caseDir_, setNames(sim_)))
                list += (list.empty() ? "" : ", ") + t.second;
            throw InputError(caseDir_.string(), 0, "",
                             "-postProcess " + selection.option() +
                                 ": no complete time directory at that time; the times: " +
                                 (list.empty() ? "none" : list));
        }
        log_ << "--> -postProcess: nothing to do: no complete time directory\n";
        return 0;
    }
    // Each function object samples once at every selected time, into
    // postProcessing/<name>/<first selected time>/ as during a run from that time; where that
    // directory is there already (the run's own samples, at every step or interval, or an
    // earlier -postProcess's), into <first selected time>_postProcess (2, 3...) beside it: the
    // written times alone would replace the run's 27 rows with 6.
    const std::string first = times.front().second;
    const auto taken = [&](const std::string& sub) {
        std::error_code ec;
        return std::any_of(control_.functions.begin(), control_.functions.end(), [&](auto& c) {
            return fs::exists(caseDir_ / "postProcessing" / c.name / sub, ec);
        });
    };
    std::string sub = first;
    for (int k = 1; taken(sub); ++k)
        sub = first + "_postProcess" + (k > 1 ? std::to_string(k) : std::string());
    if (!control_.functions.empty()) {
        if (sub != first)
            log_ << "--> -postProcess: postProcessing/<function>/" << first
                 << "/ holds the samples of the run (or of an earlier -postProcess), left as they "
                    "are; writing postProcessing/<function>/"
                 << sub << "/\n";
        else
            log_ << "-postProcess: writing postProcessing/<function>/" << sub << "/\n";
    }
    functions_.clear();
    for (const FunctionObjectConfig& c : control_.functions)
        functions_.push_back(makeFunctionObject(c, caseDir_ / "postProcessing" / c.name / sub, log_,
                                                sim_.communicator()));
    for (const auto& [nameTime, name] : times) {
        const double time = restoreTimeDirectory(name, nameTime);
        log_ << "Time = " << name << "\n";
        for (auto& f : functions_) {
            f->sample(time, sim_.fieldView());
            f->flush();
        }
    }
    log_ << "\n" << times.size() << " time directories post-processed\n";
    return times.size();
}

namespace {
/// A directory in one that is there: never its parents, so that a case directory renamed or
/// removed during the run is not made again under its old name.
void makeDirectoryIn(const fs::path& dir) {
    std::error_code ec;
    fs::create_directory(dir, ec);
    if (ec) throw WriteError(dir.string(), ec.message());
}
} // namespace

void TimeLoop::write(double time) {
    const Communicator& comm = sim_.communicator();
    if (guarded_) {
        std::optional<std::string> lost = lock_ ? lock_->lost() : std::nullopt;
        if (comm.parallel()) lost = comm.firstError(lost);
        if (lost) throw CaseLostError(*lost);
    }
    try {
        writeTime(time);
    } catch (const WriteError&) {
        // The case moved in the middle of the write (a serial run: a parallel one's processes
        // may not all be here): say that, not "No such file or directory".
        if (!comm.parallel() && lock_)
            if (const auto lost = lock_->lost()) throw CaseLostError(*lost);
        throw;
    }
}

std::string TimeLoop::writeName(double time) {
    // A name must differ from the last one written, and, but at endTime, from endTime's (the
    // run's last write there would take it).
    const double eps = 1e-9 * std::max(1.0, control_.endTime);
    const bool atEnd = time >= control_.endTime - eps;
    const auto clashes = [&](int p) {
        const std::string name = timeName(time, p);
        return name == lastWrittenName_ || (!atEnd && name == timeName(control_.endTime, p));
    };
    const int before = control_.timePrecision;
    while (control_.timePrecision < 17 && clashes(control_.timePrecision)) ++control_.timePrecision;
    const std::string name = timeName(time, control_.timePrecision);
    if (control_.timePrecision != before)
        log_ << "--> Warning: timePrecision " << before << " names the time " << numberText(time)
             << " '" << timeName(time, before) << "', as it names "
             << (timeName(time, before) == lastWrittenName_ ? "the time directory written last"
                                                            : "endTime")
             << ": increased to " << control_.timePrecision
             << " for the rest of the run, so that no time directory overwrites another (set "
                "timePrecision: "
             << control_.timePrecision << " in system/controlDict.yaml)\n";
    lastWrittenName_ = name;
    return name;
}

void TimeLoop::writeTime(double time) {
    const std::string name = writeName(time);
    const Communicator& comm = sim_.communicator();
    const VtpEncoding encoding{control_.writeFormat, control_.writeCompression};
    const auto writeSets = [&](const fs::path& dir) {
        makeDirectoryIn(dir);
        for (const ParticleSet& s : sim_.sets())
            writeVtp(s, dir / (s.name() + ".vtp"), time, encoding, sim_.previousDeltaT(),
                     timeIndex_);
    };
    const auto writeBodies = [&] { // the rigid bodies' state, for a restart
        if (!sim_.bodies().empty())
            writeFileAtomically(caseDir_ / name / FloatingBodies::fileName,
                                sim_.bodies().stateText(time));
    };
    if (!comm.parallel()) {
        writeSets(caseDir_ / name);
        writeBodies();
        series_.add(time, name);
    } else {
        // Each process its pieces, processor<N>/<time>/<set>.vtp; once every piece is whole,
        // the master the .pvtp naming them and the series entry. A failure on any process
        // stops them all with its message.
        const auto onEvery = [&](auto&& what) {
            std::optional<std::string> failed;
            try {
                what();
            } catch (const WriteError& e) {
                failed = e.what();
            }
            if (const auto e = comm.firstError(failed)) throw WriteError(*e);
        };
        onEvery([&] {
            makeDirectoryIn(caseDir_ / processorDirectory(comm.rank()));
            writeSets(caseDir_ / processorDirectory(comm.rank()) / name);
        });
        onEvery([&] {
            if (!comm.master()) return;
            const fs::path dir = caseDir_ / name;
            std::error_code ec;
            makeDirectoryIn(dir);
            for (const ParticleSet& s : sim_.sets()) {
                std::vector<std::string> pieces;
                for (int r = 0; r < comm.size(); ++r)
                    pieces.push_back("../" + processorDirectory(r) + "/" + name + "/" + s.name() +
                                     ".vtp");
                // An older .vtp of this time (reconstructPar's) would shadow the new pieces.
                fs::remove(dir / (s.name() + ".vtp"), ec);
                writePvtp(dir / (s.name() + ".pvtp"), pieces);
            }
            writeBodies();
            series_.add(time, name, ".pvtp");
        });
    }
    if (control_.purgeWrite > 0 && time > startTime_) purgeOldWrites(name);
}

void TimeLoop::purgeOldWrites(const std::string& written) {
    // First out of the series, then off the disk: the series never lists a removed time. Only
    // the .vtp files this run wrote go, and the directory when nothing else is left in it.
    std::erase(purgeQueue_, written);
    purgeQueue_.push_back(written);
    while (purgeQueue_.size() > static_cast<std::size_t>(control_.purgeWrite)) {
        const std::string old = purgeQueue_.front();
        purgeQueue_.erase(purgeQueue_.begin());
        const Communicator& comm = sim_.communicator();
        if (comm.master()) series_.remove(old);
        comm.barrier(); // out of the series before any piece goes
        std::error_code ec;
        const auto removeFrom = [&](const fs::path& dir, const std::string& extension) {
            for (const ParticleSet& s : sim_.sets()) fs::remove(dir / (s.name() + extension), ec);
            fs::remove(dir / FloatingBodies::fileName, ec);
            if (fs::is_empty(dir, ec)) fs::remove(dir, ec);
        };
        if (comm.parallel()) {
            removeFrom(caseDir_ / processorDirectory(comm.rank()) / old, ".vtp");
            if (comm.master()) removeFrom(caseDir_ / old, ".pvtp");
        } else {
            removeFrom(caseDir_ / old, ".vtp");
        }
    }
}

void TimeLoop::createFunctionObjects() {
    const std::string start = timeName(startTime_, control_.timePrecision);
    // postProcessing/<body>/<startTime>/rigidBody.dat: each rigid body's state at every step.
    if (sim_.communicator().master())
        for (const FloatingBodies::Body& b : sim_.bodies().bodies()) {
            const fs::path dir = caseDir_ / "postProcessing" / b.name / start;
            std::error_code ec;
            fs::create_directories(dir, ec);
            if (ec) throw WriteError(dir.string(), ec.message());
            auto& out =
                bodyFiles_.emplace_back(std::make_unique<std::ofstream>(dir / "rigidBody.dat"));
            if (!*out) throw WriteError((dir / "rigidBody.dat").string(), "cannot open it");
            FloatingBodies::writeHeader(*out, b);
        }
    for (const FunctionObjectConfig& c : control_.functions)
        functions_.push_back(makeFunctionObject(c, caseDir_ / "postProcessing" / c.name / start,
                                                log_, sim_.communicator()));
}

void TimeLoop::executeFunctionObjects(std::size_t step, double time, bool fieldsWritten) {
    for (std::size_t k = 0; k < bodyFiles_.size(); ++k) {
        FloatingBodies::writeRow(*bodyFiles_[k], sim_.bodies().bodies()[k], time);
        if (fieldsWritten && !bodyFiles_[k]->flush())
            throw WriteError("postProcessing/" + sim_.bodies().bodies()[k].name + "/rigidBody.dat",
                             "the stream failed");
    }
    if (functions_.empty()) return;
    const double eps = 1e-9 * std::max(1.0, control_.endTime);
    const FieldView view = sim_.fieldView(); // the state after the step, for each of them
    for (auto& f : functions_) {
        f->execute(time, view);
        if (f->due(step, time, fieldsWritten, eps)) {
            f->sample(time, view);
            f->flush();
        }
    }
}

namespace {
/// "work imbalance (largest/mean) 1.02, memory imbalance (most particles/mean) 1.09"
std::string imbalanceText(const Imbalance& i) {
    std::ostringstream s;
    s << "work imbalance (largest/mean) " << i.work << ", memory imbalance (most particles/mean) "
      << i.memory;
    return s.str();
}

/// Seconds as hours:minutes:seconds, 00:01:12.
std::string clockText(double seconds) {
    const long s = std::lround(std::max(0.0, seconds));
    std::ostringstream out;
    out << std::setfill('0') << std::setw(2) << s / 3600 << ":" << std::setw(2) << s / 60 % 60
        << ":" << std::setw(2) << s % 60;
    return out.str();
}

/// At a write: how far the case is from its startTime `base` to endTime, and the clock time
/// left at this run's pace so far (`seconds` from its start, `runStart`, a restart's time):
/// "25.0 % of endTime 1, ETA 00:01:12".
std::string progressText(double time, double base, double runStart, double endTime,
                         double seconds) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(1)
        << (endTime > base ? 100.0 * (time - base) / (endTime - base) : 100.0) << " % of endTime "
        << std::defaultfloat << std::setprecision(6) << endTime << ", ETA "
        << (time > runStart ? clockText(seconds * (endTime - time) / (time - runStart))
                            : std::string("--:--:--"));
    return out.str();
}
} // namespace

void TimeLoop::writeInitial() {
    if (startTime_ != sim_.time()) sim_.start(startTime_);
    if (sim_.communicator().master()) series_.reset({});
    write(startTime_);
}

RunSummary TimeLoop::run() {
    RunSummary summary;
    summary.startTime = startTime_;
    const double clock0 = clockTime();
    const double eps = 1e-9 * std::max(1.0, control_.endTime);

    // The series lists what earlier runs wrote before the start time, and the restart's own
    // time directory (by its name: its rounded name may lie above the exact time), written once.
    std::vector<std::pair<double, std::string>> earlier;
    for (const auto& [t, name] : listTimeDirectories(caseDir_, setNames(sim_)))
        if (t < startTime_ - eps || name == restartName_) earlier.emplace_back(t, name);
    const Communicator& comm = sim_.communicator();
    if (comm.master()) series_.reset(earlier);

    log_ << "Particles: " << sim_.count(ParticleKind::fluid) << " fluid, "
         << sim_.count(ParticleKind::wall) << " wall";
    const std::vector<std::size_t> sizes = sim_.setSizes();
    for (std::size_t k = 0; k < sizes.size(); ++k)
        log_ << (k == 0 ? "  (" : ", ") << sim_.sets()[k].name() << " " << sizes[k];
    log_ << ")\n";
    if (comm.parallel())
        log_ << "Parallel run: " << comm.size() << " processes, " << imbalanceText(sim_.imbalance())
             << "\n";
    log_ << "Speed of sound c0 = " << sim_.eos().soundSpeed() << " m/s, support radius "
         << sim_.config().particles.supportRadius << " m\n\nStarting time loop\n\n";

    double time = startTime_;
    if (!restarted_) { // a restart started the simulation at its own time
        if (time != sim_.time()) sim_.start(time);
        write(time); // a restart's time directory is already there
        ++summary.writes;
    }
    if (time >= control_.endTime - eps)
        log_ << "--> the start time " << time << " is not before endTime " << control_.endTime
             << ": nothing to run\n";
    const double interval = control_.writeInterval;
    // Write times on the grid of controlDict's startTime, so that a restart writes (and, with
    // adjustableRunTime, steps) where the uninterrupted run does.
    const double base = control_.startTime;
    auto advanceWriteTime = [&] {
        if (control_.writeControl != WriteControl::timeStep)
            nextWriteTime_ = base + interval * std::floor((time - base) / interval + 1.0 + 1e-9);
    };
    advanceWriteTime();
    createFunctionObjects();
    executeFunctionObjects(0, time, true);

    std::size_t step = 0;
    while (time < control_.endTime - eps) {
        const double landOn = control_.writeControl == WriteControl::adjustableRunTime
                                  ? nextWriteTime_
                                  : std::numeric_limits<double>::infinity();
        const StepReport report =
            threads_.timed([&] { return sim_.advance(landOn, control_.endTime); });
        const double dt = report.deltaT;
        time = sim_.time();
        ++step;
        ++timeIndex_;
        ++stepsSinceWrite_;
        if (report.removed) {
            summary.removed += report.removed;
            log_ << "--> " << report.removed << " fluid particle(s) left the domain at time "
                 << time << " and were removed (particle " << report.lastRemovedId << " at ("
                 << report.lastRemovedPosition.transpose() << "))\n";
        }

        if (report.rebalanced)
            log_ << "--> load balancing at time " << time << ": "
                 << imbalanceText(report.imbalanceBefore)
                 << " (grown past maxImbalance or maxMemoryImbalance), repartitioned: "
                 << imbalanceText(report.imbalanceAfter) << "\n";

        // Stop requests: a signal or stopAt (re-read when controlDict.yaml changes). In
        // parallel, the master reads controlDict.yaml and every process hears of any signal:
        // they all stop at the same step.
        if (control_.runTimeModifiable && comm.master()) rereadControlDict();
        int signal = StopSignals::received();
        if (comm.parallel()) {
            std::array<double, 3> agreed = {static_cast<double>(signal), -1.0,
                                            -std::numeric_limits<double>::infinity()};
            if (comm.master()) {
                agreed[1] = static_cast<double>(control_.stopAt);
                agreed[2] = control_.endTime;
            }
            comm.max(agreed);
            signal = static_cast<int>(agreed[0]);
            control_.stopAt = static_cast<StopAt>(static_cast<int>(agreed[1]));
            control_.endTime = agreed[2];
        }
        const bool stopNow = signal != 0 || control_.stopAt == StopAt::writeNow ||
                             control_.stopAt == StopAt::noWriteNow;
        const bool writeBeforeStop = signal != 0 || control_.stopAt == StopAt::writeNow;

        const bool writeNow = control_.writeControl == WriteControl::timeStep
                                  ? static_cast<double>(stepsSinceWrite_) >= control_.writeInterval
                                  : time >= nextWriteTime_ - eps;
        const bool last = time >= control_.endTime - eps;
        const bool writing = writeNow || last || (stopNow && writeBeforeStop);
        if (writing) {
            const FluidStatistics now = sim_.statistics();
            const double h = sim_.config().particles.smoothingLength();
            write(time);
            ++summary.writes;
            log_ << "Time = " << timeName(time, control_.timePrecision) << " ("
                 << progressText(time, base, startTime_, control_.endTime, clockTime() - clock0)
                 << ")\n"
                 << "deltaT = " << dt << "  steps = " << stepsSinceWrite_ << " (" << timeIndex_
                 << " in all)\n"
                 << "Courant Number max: " << flowCourantNumber(dt, h, now.vMax) << "  acoustic: "
                 << acousticCourantNumber(dt, h, sim_.eos().soundSpeed(), now.vMax)
                 << "  |U| max: " << now.vMax << " m/s\n"
                 << "Compression max (rho/rho0 - 1): " << now.compression
                 << "  free-surface density deficit max (1 - rho/rho0): " << now.deficit << "\n"
                 << "Fluid particles: " << now.nParticles
                 << "  inside walls: " << sim_.insideWalls()
                 << "  stopped at a wall since the start: " << sim_.stoppedAtWalls() << "\n"
                 << "Threads: " << omp_get_max_threads() << "\n";
            if (comm.parallel()) log_ << "Imbalance: " << imbalanceText(sim_.imbalance()) << "\n";
            log_ << "Writing time directory " << timeName(time, control_.timePrecision) << "\n"
                 << "ExecutionTime = " << std::fixed << std::setprecision(2) << executionTime()
                 << " s  ClockTime = " << std::setprecision(0) << clockTime() - clock0 << " s\n\n"
                 << std::defaultfloat << std::setprecision(6);
            log_.flush();
            if (!log_) throw WriteError("the log (standard output)", "the stream failed");
            stepsSinceWrite_ = 0;
            advanceWriteTime();
        }
        executeFunctionObjects(step, time, writing);
        if (stopNow || (control_.stopAt == StopAt::nextWrite && writing)) {
            log_ << "--> stopping at time " << timeName(time, control_.timePrecision) << ": "
                 << (signal ? std::string(StopSignals::name(signal)) + " received"
                            : std::string("stopAt in controlDict.yaml"))
                 << (writing ? ", time directory written" : ", nothing written") << "\n";
            break;
        }
    }
    summary.endTime = time;
    summary.steps = step;
    summary.clockSeconds = clockTime() - clock0;
    return summary;
}

} // namespace sph
