#pragma once
/// \file TimeFolder.hpp
/// \brief Atomic writing of a time folder: write into a hidden temporary folder, then rename.

#include <filesystem>
#include <functional>
#include <iosfwd>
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

    /// Remove stale temporaries left by killed runs: hidden '.<name>.tmp-<pid>' folders
    /// whose process is gone. A '.<name>.old-<pid>' folder (a run killed inside commit())
    /// is renamed back to <name> when <name> is missing, as it is the only complete copy,
    /// and removed otherwise. Folders of live processes are left alone.
    static void removeStale(const std::filesystem::path& caseDir);

private:
    std::filesystem::path tmp_;
    std::filesystem::path final_;
    bool committed_ = false;
};

/// Write 'text' to 'file' atomically (temporary + rename).
void writeFileAtomic(const std::filesystem::path& file, const std::string& text);
/// Same, streaming: 'writer' fills a binary ofstream opened on 'file'.tmp-<pid>, which is
/// renamed onto 'file' when writer returns (removed if it throws).
void writeFileAtomic(const std::filesystem::path& file,
                     const std::function<void(std::ostream&)>& writer);

} // namespace wcsph::io
