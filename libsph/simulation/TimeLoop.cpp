// The run: its time loop, its writes (time directories, the series file, the function objects)
// and its log; reading the time directories back is TimeLoopRestart.cpp.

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
#include <omp.h>
#include <optional>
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
      series_(seriesFilePath(caseDir_), sim.setNames()), startTime_(control_.startTime) {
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
    for (const auto& [t, name] : listTimeDirectories(caseDir_, sim_.setNames()))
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
