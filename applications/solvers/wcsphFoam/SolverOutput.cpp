#include "SolverOutput.hpp"

#include "io/case/TimeFolder.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"

#include <iomanip>
#include <sstream>

namespace wcsph::solver {

namespace fs = std::filesystem;

namespace {
std::string bufferDict(const boundaries::OpenBoundaries& open) {
    const auto& c = open.counters();
    std::ostringstream s;
    s << std::setprecision(17);
    s << io::foamFileHeader("ascii", "dictionary", "\"uniform\"", "buffers");
    s << "// State of the inflow/outflow buffers, for an exact restart.\n";
    s << "nextId      " << open.nextId() << ";\n";
    s << "entered     " << c.entered << ";\n";
    s << "created     " << c.created << ";\n";
    s << "toOutlet    " << c.toOutlet << ";\n";
    s << "removed     " << c.removed << ";\n";
    s << "backflow    " << c.backflow << ";\n";
    s << "massIn      " << c.massIn << ";\n";
    s << "massOut     " << c.massOut << ";\n";
    return s.str();
}
} // namespace

void writeTimeFolder(const io::Time& runTime, const ParticleSet& ps,
                     const boundaries::OpenBoundaries& open) {
    const std::string name = runTime.timeName();
    io::TimeFolder tf(runTime.caseDir(), name);
    io::writeParticles(tf.path() / "particles", ps, runTime.fieldOptions(name + "/particles"));
    runTime.writeUniformTime(tf.path());
    fs::create_directories(tf.path() / "uniform");
    io::writeFileAtomic(tf.path() / "uniform" / "buffers", bufferDict(open));
    tf.commit();
}

fs::path writeFailedState(const io::Time& runTime, const ParticleSet& ps,
                          const std::string& reason) {
    const std::string name = "failed." + runTime.timeName();
    io::TimeFolder tf(runTime.caseDir(), name);
    io::FieldWriteOptions opt;
    opt.format = io::WriteFormat::ascii;
    opt.precision = 17;
    opt.location = name + "/particles";
    io::writeParticles(tf.path() / "particles", ps, opt);
    runTime.writeUniformTime(tf.path());
    io::writeFileAtomic(tf.path() / "reason", reason + "\n");
    tf.commit();
    return runTime.caseDir() / name;
}

void readBufferState(const fs::path& timeDir, const ParticleSet& ps,
                     boundaries::OpenBoundaries& open) {
    const fs::path file = timeDir / "uniform" / "buffers";
    if (!fs::exists(file)) {
        open.setNextId(ps.nextId());
        return;
    }
    const auto d = io::Dictionary::read(file);
    auto& c = open.counters();
    open.setNextId(d.get<Label>("nextId"));
    c.entered = d.get<Label>("entered");
    c.created = d.get<Label>("created");
    c.toOutlet = d.get<Label>("toOutlet");
    c.removed = d.get<Label>("removed");
    c.backflow = d.getOrDefault<Label>("backflow", 0);
    c.massIn = d.get<double>("massIn");
    c.massOut = d.get<double>("massOut");
    if (open.nextId() < ps.nextId()) {
        throw d.error("nextId", "smaller than the largest particle id + 1 (" +
                                    std::to_string(ps.nextId()) + ")");
    }
}

} // namespace wcsph::solver
