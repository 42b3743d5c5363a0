// TimeLoop's reading of the time directories back: a restart from the latest complete one
// (startFrom latestTime), its checks, and -postProcess over written times.

#include "core/Error.hpp"
#include "core/TimeName.hpp"
#include "io/PvtpFile.hpp"
#include "io/VtkParticleIO.hpp"
#include "simulation/TimeLoop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sph {

namespace fs = std::filesystem;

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
    requireTheCasesSets(caseDir_, sim_.setNames());
    // The newest time directory whose every file reads back whole; the ones after it are
    // skipped, each with its reason, and left on disk for the run to overwrite.
    std::vector<std::string> skipped;
    const auto times = listTimeDirectories(caseDir_, sim_.setNames(), &skipped);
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
    // Every time tried was refused, its particles read after the initial ones were released:
    // those again, from the case's files.
    if (!times.empty()) sim_.remakeParticles(readCase(caseDir_).sets);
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
    const Communicator& comm = sim_.communicator();
    const std::size_t setCount = sim_.sets().size();
    sim_.releaseParticles(); // not held beside the time's
    // Every process reads the whole time (a serial run's .vtp, or every piece of a parallel
    // one, of any number of processes, a piece at a time), in parallel twice: first its share
    // of each set's ids (Simulation::shareOf), which it checks, keeping only their positions,
    // from which the cuts are found together; then the particles of its own subdomain, so that
    // none is sent anywhere. The first read keeps the particles of no id of the set's too, to
    // name them.
    const auto read = [&](std::size_t q, const KeepParticle& keep) {
        const std::string& set = sim_.sets()[q].name();
        const fs::path file = caseDir_ / name / (set + ".vtp");
        VtpParticles in = readTimeDirectorySet(caseDir_ / name, set,
                                               std::numeric_limits<double>::infinity(), keep);
        if (in.hasTime && !(std::isfinite(in.time) && in.time >= 0.0))
            throw InputError(file.string(), 0, "",
                             "its TimeValue " + numberText(in.time) +
                                 " is not a time (a finite number, 0 or more)");
        if (in.velocity.size() != in.points.size() || in.density.size() != in.points.size() ||
            in.mass.size() != in.points.size() || in.id.size() != in.points.size())
            throw InputError(file.string(), 0, "", "the file lacks velocity, density, mass or id");
        return in;
    };
    std::vector<ParticleSet> restored;
    const auto keepRead = [&](std::size_t q, const VtpParticles& in) {
        const ParticleSet& s = sim_.sets()[q];
        ParticleSet& r = restored.emplace_back(s.name(), s.kind());
        r.reserve(in.points.size());
        for (std::size_t i = 0; i < in.points.size(); ++i)
            r.add(in.points[i], in.velocity[i], in.mass[i], in.density[i], in.id[i]);
    };
    std::vector<std::vector<Vec3>> shares(setCount); // parallel: the positions of each share
    for (std::size_t q = 0; q < setCount; ++q) {
        const ParticleSet& s = sim_.sets()[q];
        const Simulation::IdRange ids = sim_.initialIds()[q], mine = sim_.shareOf(ids);
        const auto share = [&](std::int64_t id, const Vec3&) {
            return (id >= mine.first && id < mine.first + mine.count) || id < ids.first ||
                   id >= ids.first + ids.count;
        };
        const fs::path file = caseDir_ / name / (s.name() + ".vtp");
        VtpParticles in;
        inputErrorsTogether(comm, [&] {
            in = read(q, share);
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
        if (comm.parallel())
            shares[q] = std::move(in.points);
        else
            keepRead(q, in);
    }
    std::optional<Decomposition> cuts;
    if (comm.parallel()) {
        cuts = sim_.cutsOf(shares);
        std::vector<std::vector<Vec3>>().swap(shares);
        const auto ours = [&](std::int64_t, const Vec3& x) {
            return cuts->subdomainOf(x) == comm.rank();
        };
        for (std::size_t q = 0; q < setCount; ++q) {
            VtpParticles in;
            inputErrorsTogether(comm, [&] { in = read(q, ours); });
            keepRead(q, in);
        }
    }
    if (!sim_.bodies().empty()) { // the rigid bodies' state, which the walls' particles follow
        const fs::path file = caseDir_ / name / FloatingBodies::fileName;
        if (!fs::exists(file))
            throw InputError(file.string(), 0, "",
                             "missing: the case has rigid bodies, whose state a restart reads "
                             "from this file of the time directory");
        sim_.restoreBodies(file);
    }
    sim_.restart(std::move(restored), exactTime, previousDeltaT, std::move(cuts));
    timeIndex_ = std::max<std::int64_t>(timeIndex, 0); // files written before it: from 0
    return exactTime;
}

std::size_t TimeLoop::postProcess(const TimeSelection& selection) {
    std::vector<std::string> skipped;
    auto times = listTimeDirectories(caseDir_, sim_.setNames(), &skipped);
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
            for (const auto& t : listTimeDirectories(caseDir_, sim_.setNames()))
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

} // namespace sph
