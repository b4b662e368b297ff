#pragma once
/// \file Application.hpp
/// \brief The one runner of every application main(): arguments, banner, error ladder and
/// exit codes.
///
///   int main(int argc, char** argv) {
///       wcsph::Application app(argc, argv, "jumpGenerate", "Generate the initial particles");
///       app.args().addBool("-overwrite", "replace an existing 0/ folder");
///       return app.run([](const wcsph::Args& args) { ...; return wcsph::exitSuccess; });
///   }
///
/// run() parses the command line (-help prints the usage and returns 0), applies -threads
/// when the application declared it (addThreadsOption), prints the banner and calls the body
/// inside the error ladder:
///   wcsph::Error (input, case, argument, divergence)  "--> wcsph FATAL ERROR:"      exit 1
///   std::filesystem::filesystem_error (read-only case, a file for a folder)          exit 1
///   any other std::exception (a bug)                   "--> wcsph FATAL ERROR (internal):" 2
/// Output on std::cout is flushed before the message, which goes to std::cerr.

#include "core/Args.hpp"

#include <functional>
#include <iosfwd>
#include <string>

namespace wcsph {

/// Exit statuses of every application (doc/architecture-apps.md, README "Exit status").
enum ExitCode : int {
    exitSuccess = 0, ///< done; also after -help and after a signal (SIGINT/SIGTERM) stop
    exitFailure = 1, ///< bad input, case or command line; a diverged run; jumpSample -check
    exitInternal = 2 ///< an internal error (a bug): please report it
};

class Application {
public:
    /// The body of main(): everything after the banner. Returns an ExitCode.
    using Body = std::function<int(const Args&)>;

    Application(int argc, char** argv, std::string name, std::string description);

    /// Declare the options before run().
    Args& args() { return args_; }
    /// -threads N: the number of OpenMP threads, checked and applied before the banner.
    void addThreadsOption();

    /// Parse, print the banner and run 'body' inside the error ladder; main() returns this.
    int run(const Body& body);

    /// The ladder's message block for 'message' (used by run(); public for the tests).
    static void printFatal(std::ostream& err, const std::string& message, bool internal);
    /// 'message' as the user reads it: hidden temporaries ('.0.01.tmp-<pid>') named by their
    /// final name ('0.01').
    static std::string userMessage(const std::string& message);

private:
    void applyThreads() const;
    /// -case DIR that exists but is not a directory: an ArgumentError.
    void checkCase() const;

    Args args_;
    bool threads_ = false;
};

} // namespace wcsph
