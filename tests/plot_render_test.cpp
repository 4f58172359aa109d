// The SVG as a browser shows it: headless Chromium renders it to a PNG of the requested size that
// is not blank, whose heat-map pixels have the colours of the colour map. Skipped (with the reason)
// where Chromium is not installed; scripts/install-deps installs it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analysis.hpp"
#include "plot/plot.hpp"
#include "plot/svg.hpp"
#include "support/analyze_spec.hpp"
#include "support/cli_run.hpp"
#include "support/robots.hpp"

namespace kinegen::test {
namespace {

namespace fs = std::filesystem;

std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/bin:/bin");
    std::string d;
    while (std::getline(dirs, d, ':')) {
      const fs::path p = fs::path(d) / name;
      std::error_code ec;
      if (fs::exists(p, ec) && !fs::is_directory(p, ec)) return p.string();
    }
  }
  return {};
}

uint32_t be32(const std::string& s, size_t at) {
  return (static_cast<uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
         (static_cast<unsigned char>(s[at + 1]) << 16) |
         (static_cast<unsigned char>(s[at + 2]) << 8) | static_cast<unsigned char>(s[at + 3]);
}

TEST(PlotRender, HeadlessChromiumRendersTheSvg) {
  const std::string chromium = find_chromium();
  if (chromium.empty())
    GTEST_SKIP() << "Chromium is not installed (Debian package 'chromium'; scripts/install-deps "
                    "installs it): rendering check skipped";
  AnalysisOptions o;
  o.quiet = true;
  Analysis a = analyze(parse_robot_spec_file(robot_path("ur5")), o);
  plot::PlotRequest req;
  req.x = 2;
  req.y = 4;
  req.fixed.resize(6);
  req.fixed[1] = -M_PI / 2;
  req.nx = req.ny = 100;
  const plot::PlotResult r = plot::make_plot(a, req);

  TempDir tmp;
  const fs::path svg = tmp.path / "ur5.svg", png = tmp.path / "ur5.png",
                 profile = tmp.path / "profile";
  std::ofstream(svg, std::ios::binary) << r.svg;
  // The picture's size, from the SVG itself.
  const auto wpos = r.svg.find("width=\""), hpos = r.svg.find("height=\"");
  const int W = std::stoi(r.svg.substr(wpos + 7)), H = std::stoi(r.svg.substr(hpos + 8));
  // Chromium is a large outside program that can hang in a sandbox (a lookup that never
  // answers, a missing /dev/shm): bounded, so that it cannot stall the suite. A browser that
  // did not finish says nothing about the SVG: the check is skipped then, with the reason.
  constexpr int kChromiumSeconds = 120;
  const std::string cmd =
      "timeout -k 5 " + std::to_string(kChromiumSeconds) + " '" + chromium +
      "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--hide-scrollbars --user-data-dir='" +
      profile.string() + "' --screenshot='" + png.string() +
      "' --window-size=" + std::to_string(W) + "," + std::to_string(H) + " 'file://" +
      svg.string() + "' >'" + (tmp.path / "log").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  if (WIFEXITED(status) && (WEXITSTATUS(status) == 124 || WEXITSTATUS(status) == 137))
    GTEST_SKIP() << "Chromium did not finish within " << kChromiumSeconds
                 << " s here: rendering check not run\n"
                 << read_file(tmp.path / "log");
  ASSERT_TRUE(fs::exists(png)) << "chromium exit " << status << ":\n"
                               << read_file(tmp.path / "log");
  const std::string bytes = read_file(png);
  ASSERT_GT(bytes.size(), 33u);
  ASSERT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(static_cast<int>(be32(bytes, 16)), W);
  EXPECT_EQ(static_cast<int>(be32(bytes, 20)), H);

  // Pixels: Chromium's PNG uses dynamic Huffman codes; Python's zlib decodes it (python3 is one of
  // the project's dependencies). Prints "distinct_colours non_white_fraction r g b" where r g b is
  // the pixel at the centre of the heat map's cell (i, j) chosen below.
  const int i = 30, j = 70;
  const double cx = 92 + 480.0 * i / (req.nx - 1),
               cy = 100 + 480.0 * (1 - static_cast<double>(j) / (req.ny - 1));
  const fs::path script = tmp.path / "pixels.py";
  std::ofstream(script)
      << "import struct, sys, zlib\n"
         "d = open(sys.argv[1], 'rb').read()\n"
         "i = 8; idat = b''\n"
         "while i < len(d):\n"
         "    n, = struct.unpack('>I', d[i:i+4]); t = d[i+4:i+8]\n"
         "    if t == b'IHDR': w, h, bd, ct = struct.unpack('>IIBB', d[i+8:i+18])\n"
         "    if t == b'IDAT': idat += d[i+8:i+8+n]\n"
         "    i += 12 + n\n"
         "bpp = {2: 3, 6: 4}[ct]; raw = zlib.decompress(idat); stride = w * bpp\n"
         "rows = []; prev = bytearray(stride)\n"
         "for y in range(h):\n"
         "    f = raw[y*(stride+1)]; line = bytearray(raw[y*(stride+1)+1:(y+1)*(stride+1)])\n"
         "    for x in range(stride):\n"
         "        a = line[x-bpp] if x >= bpp else 0; b = prev[x]; c = prev[x-bpp] if x >= bpp "
         "else 0\n"
         "        if f == 1: line[x] = (line[x] + a) & 255\n"
         "        elif f == 2: line[x] = (line[x] + b) & 255\n"
         "        elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255\n"
         "        elif f == 4:\n"
         "            p = a + b - c; pa, pb, pc = abs(p-a), abs(p-b), abs(p-c)\n"
         "            line[x] = (line[x] + (a if pa <= pb and pa <= pc else (b if pb <= pc else "
         "c))) & 255\n"
         "    rows.append(bytes(line)); prev = line\n"
         "cols = set(); nonwhite = 0\n"
         "for y in range(0, h, 2):\n"
         "    for x in range(0, w, 2):\n"
         "        px = rows[y][x*bpp:x*bpp+3]; cols.add(px); nonwhite += px != b'\\xff\\xff\\xff'\n"
         "X, Y = int(sys.argv[2]), int(sys.argv[3]); p = rows[Y][X*bpp:X*bpp+3]\n"
         "print(len(cols), nonwhite / ((h//2) * (w//2)), p[0], p[1], p[2])\n";
  const fs::path out = tmp.path / "pixels.txt";
  const std::string py = "python3 '" + script.string() + "' '" + png.string() + "' " +
                         std::to_string(static_cast<int>(cx)) + " " +
                         std::to_string(static_cast<int>(cy)) + " >'" + out.string() + "' 2>&1";
  if (std::system(py.c_str()) != 0) {
    // Without Python the file size still tells a rendered heat map from a blank page.
    EXPECT_GT(bytes.size(), 20000u) << "python3 unavailable; a blank page would be a few kB";
    return;
  }
  std::istringstream res(read_file(out));
  int distinct = 0, pr = 0, pg = 0, pb = 0;
  double non_white = 0;
  res >> distinct >> non_white >> pr >> pg >> pb;
  EXPECT_GT(distinct, 200) << "the rendering looks blank";
  EXPECT_GT(non_white, 0.3);
  const auto want = plot::colour_scale(r.measure, r.min, r.max).colour(r.grid.at(i, j));
  EXPECT_NEAR(pr, want.r, 12) << "heat map pixel";
  EXPECT_NEAR(pg, want.g, 12);
  EXPECT_NEAR(pb, want.b, 12);
}

}  // namespace
}  // namespace kinegen::test
