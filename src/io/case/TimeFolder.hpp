#pragma once
/// \file TimeFolder.hpp
/// \brief Atomic writing of a time folder: write into a hidden temporary folder, then rename.

#include <filesystem>
#include <string>

namespace wcsph::io {

/// Usage:
///   TimeFolder tf(caseDir, "0.1");
///   writeParticles(tf.path() / "particles", ...); runTime.writeUniformTime(tf.path());
///   tf.commit();            // rename caseDir/.0.1.tmp-<pid> -> caseDir/0.1 (replacing it)
/// If commit() is never called (exception, signal), the destructor removes the temporary.
/// A killed process leaves only a hidden '.<name>.tmp-*' folder, which listTimes ignores
/// and the next run removes.
class TimeFolder {
public:
    TimeFolder(const std::filesystem::path& caseDir, const std::string& name);
    ~TimeFolder();
    TimeFolder(const TimeFolder&) = delete;
    TimeFolder& operator=(const TimeFolder&) = delete;

    const std::filesystem::path& path() const { return tmp_; }
    std::filesystem::path finalPath() const { return final_; }
    void commit();

    /// Remove stale temporaries left by killed runs.
    static void removeStale(const std::filesystem::path& caseDir);

private:
    std::filesystem::path tmp_;
    std::filesystem::path final_;
    bool committed_ = false;
};

/// Write 'text' to 'file' atomically (temporary + rename).
void writeFileAtomic(const std::filesystem::path& file, const std::string& text);

} // namespace wcsph::io
