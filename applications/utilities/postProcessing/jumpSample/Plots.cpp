#include "Plots.hpp"

#include "io/case/TimeFolder.hpp"

#include <cstdlib>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <system_error>

namespace wcsph::jumpSample {

namespace fs = std::filesystem;

namespace {

std::string num(Scalar v) {
    std::ostringstream os;
    os << std::setprecision(6) << v;
    return os.str();
}

/// A single-quoted shell word.
std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return out + "'";
}

/// gnuplot terminal size and aspect handling for a picture of the domain: a true aspect
/// ratio when the domain is not too flat, else a wide picture with the depth stretched.
struct Frame {
    int width = 1400;
    int height = 450;
    bool trueAspect = false;
};

Frame frameFor(const PlotRequest& r) {
    Frame f;
    const Scalar ratio = (r.xMax - r.xMin) / r.yMax;
    if (ratio <= 4) {
        f.trueAspect = true;
        f.width = 900;
        f.height = static_cast<int>(900 / ratio * 0.9) + 120;
    }
    return f;
}

} // namespace

std::string plotScript(const PlotRequest& r, std::vector<std::string>& pngs) {
    std::ostringstream s;
    s << "# gnuplot script written by jumpSample; rerun with: gnuplot plots.gp\n"
      << "# (in postProcessing/jumpSample). Pictures go to <name>.tmp first; jumpSample\n"
      << "# renames them when gnuplot has finished.\n"
      << "pngterm = (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) ? "
         "\"pngcairo enhanced font 'sans,11'\" : \"png\"\n"
      << "set grid\n"
      << "set xrange [" << num(r.xMin) << ":" << num(r.xMax) << "]\n"
      << "set yrange [0:" << num(r.yMax) << "]\n"
      << "set xlabel 'x [m]'\n";

    if (!r.profileTimes.empty()) {
        pngs.push_back("surfaceProfile.png");
        s << "\n# Free surface at the last write times, with the reference depths.\n"
          << "set terminal @pngterm size 1400,500\n"
          << "set output 'surfaceProfile.png.tmp'\n"
          << "set title \"" << r.title << ": free surface h(x)\" noenhanced\n"
          << "set ylabel 'depth h [m]'\n"
          << "set key below horizontal\n"
          << "plot ";
        bool first = true;
        for (const std::string& t : r.profileTimes) {
            s << (first ? "" : ", \\\n     ") << "'" << t << "/surface.dat' using 1:2 "
              << "with lines lw 2 title 't = " << t << " s'";
            first = false;
        }
        const char* colours[] = {"#000000", "#d62728", "#2ca02c", "#9467bd"};
        std::size_t k = 0;
        for (const auto& [name, value] : r.levels) {
            s << ", \\\n     " << num(value) << " with lines dt 2 lw 1.5 lc rgb '"
              << colours[k++ % 4] << "' title '" << name << " = " << num(value) << " m'";
        }
        s << "\nunset output\n";
    }

    const Frame f = frameFor(r);
    // A blue-cyan-yellow-red map, like the paper's field pictures.
    s << "\nset palette defined (0 '#00007f', 1 '#0000ff', 3 '#00ffff', 5 '#ffff00', "
         "7 '#ff0000', 8 '#7f0000')\n"
      << "set ylabel 'y [m]'\n"
      << (f.trueAspect ? "set size ratio -1\n" : "set size noratio\n");
    const std::string stretch = f.trueAspect ? "" : " (depth stretched)";
    // The structures, grey behind the particles.
    int object = 1;
    for (const auto& outline : r.solids) {
        if (outline.size() < 3) {
            continue;
        }
        s << "set object " << object++ << " polygon from ";
        for (std::size_t k = 0; k <= outline.size(); ++k) {
            const Vector2& p = outline[k % outline.size()];
            s << (k ? " to " : "") << num(p.x()) << "," << num(p.y());
        }
        s << " fillstyle solid 1.0 fillcolor rgb '#a0a0a0' lw 0 behind\n";
    }
    const struct {
        const char* prefix;
        int column;
        const char* label;
    } fields[] = {{"U", 3, "velocity magnitude |U| [m/s]"}, {"rho", 4, "density rho [kg/m^3]"}};
    for (const std::string& t : r.fieldTimes) {
        for (const auto& fd : fields) {
            const std::string png = std::string(fd.prefix) + "_" + t + ".png";
            pngs.push_back(png);
            s << "\nset terminal @pngterm size " << f.width << "," << f.height << "\n"
              << "set output '" << png << ".tmp'\n"
              << "set title \"" << r.title << ": " << fd.label << ", t = " << t << " s"
              << stretch << "\" noenhanced\n"
              << "set cbrange [*:*]\n"
              << "plot '" << t << "/particles.dat' using 1:2:" << fd.column
              << " with points pt 7 ps " << num(r.pointSize) << " palette notitle\n"
              << "unset output\n";
        }
    }
    return s.str();
}

bool haveGnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

std::vector<fs::path> makePlots(const PlotRequest& r, std::ostream& log) {
    std::vector<fs::path> made;
    if (!haveGnuplot()) {
        log << "Warning: gnuplot not found: no PNG plots (install it with "
               "'apt-get install gnuplot-nox')\n";
        return made;
    }
    std::vector<std::string> pngs;
    io::writeFileAtomic(r.dir / "plots.gp", plotScript(r, pngs));
    const std::string cmd =
        "cd " + shellQuote(r.dir.string()) + " && gnuplot plots.gp > gnuplot.log 2>&1";
    const int status = std::system(cmd.c_str());
    std::error_code ec;
    for (const std::string& png : pngs) {
        const fs::path tmp = r.dir / (png + ".tmp");
        if (status == 0 && fs::exists(tmp, ec) && fs::file_size(tmp, ec) > 0) {
            fs::rename(tmp, r.dir / png, ec);
            if (!ec) {
                made.push_back(r.dir / png);
                continue;
            }
        }
        fs::remove(tmp, ec);
    }
    if (status != 0) {
        log << "Warning: gnuplot failed (see " << (r.dir / "gnuplot.log").string()
            << "): no PNG plots\n";
    }
    return made;
}

} // namespace wcsph::jumpSample
