// quadtwist::html: the float32/base64 encoder, the Markdown renderer and write_report on
// hand-made folders (docs/report-html.md). The pages themselves are checked in headless
// Chromium by tests/html/browser_check.py.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "quadtwist/html/encode.hpp"
#include "quadtwist/html/markdown.hpp"
#include "quadtwist/html/report.hpp"
#include "quadtwist/io/scenario_io.hpp"

namespace fs = std::filesystem;
using namespace quadtwist::html;

namespace {

TEST(HtmlEncode, Base64MatchesRfc4648Vectors) {
  // RFC 4648 section 10.
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  for (const char* s : {"", "f", "fo", "foo", "foob", "fooba", "foobar"})
    EXPECT_EQ(base64_decode(base64_encode(s)), s);
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  EXPECT_EQ(base64_decode(base64_encode(all)), all);
  EXPECT_THROW(base64_decode("Zm9"), std::invalid_argument);
  EXPECT_THROW(base64_decode("Zm9*"), std::invalid_argument);
  EXPECT_THROW(base64_decode("Z=9v"), std::invalid_argument);
}

TEST(HtmlEncode, Float32IsLittleEndianIeee) {
  // 1.0f = 0x3F800000 → bytes 00 00 80 3F; -2.0f = 0xC0000000 → 00 00 00 C0.
  EXPECT_EQ(encode_float32({1.0}), base64_encode(std::string("\x00\x00\x80\x3f", 4)));
  EXPECT_EQ(encode_float32({1.0, -2.0}),
            base64_encode(std::string("\x00\x00\x80\x3f\x00\x00\x00\xc0", 8)));
}

TEST(HtmlEncode, Float32RoundTripKeepsSevenDigitsAndGaps) {
  const std::vector<double> v = {0.0,
                                 -0.0,
                                 3.141592653589793,
                                 -1.0e-30,
                                 12.429369013792426,
                                 19.999,
                                 1.0e30,
                                 std::numeric_limits<double>::quiet_NaN()};
  const auto back = decode_float32(encode_float32(v));
  ASSERT_EQ(back.size(), v.size());
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    EXPECT_EQ(back[i], static_cast<float>(v[i])) << i;
    EXPECT_LE(std::abs(back[i] - v[i]), 6e-8 * std::abs(v[i])) << i;  // 2^-24 relative
  }
  EXPECT_TRUE(std::signbit(back[1]));
  EXPECT_TRUE(std::isnan(back.back()));
}

TEST(HtmlMarkdown, RendersTheBlocksOfOurReports) {
  const std::string md =
      "# Campaign `smoke.yaml`\n\nBase *scenario* with **bold** and a [link](worst/a.yaml).\n\n"
      "| controller | success |\n|---|--:|\n| astsmc | 16/16 |\n| pid | 1 < 2 |\n\n"
      "- one\n- two `x|y`\n\n1. first\n2. second\n\n```\nquadtwist run <x>\n```\n\n> quoted\n";
  const std::string h = markdown_to_html(md);
  EXPECT_NE(h.find("<h1>Campaign <code>smoke.yaml</code></h1>"), std::string::npos) << h;
  EXPECT_NE(h.find("<p>Base <em>scenario</em> with <strong>bold</strong> and a "
                   "<a href=\"worst/a.yaml\">link</a>.</p>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<thead><tr><th>controller</th><th style=\"text-align:right\">success</th>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<tr><td>pid</td><td style=\"text-align:right\">1 &lt; 2</td></tr>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<ul>\n<li>one</li>\n<li>two <code>x|y</code></li>\n</ul>"), std::string::npos)
      << h;
  EXPECT_NE(h.find("<ol>\n<li>first</li>\n<li>second</li>\n</ol>"), std::string::npos) << h;
  EXPECT_NE(h.find("<pre><code>quadtwist run &lt;x&gt;\n</code></pre>"), std::string::npos) << h;
  EXPECT_NE(h.find("<blockquote>\n<p>quoted</p>\n</blockquote>"), std::string::npos) << h;
}

TEST(HtmlMarkdown, EscapesMarkupAndNeutralisesScriptLinks) {
  const std::string h =
      markdown_to_html("<script>x</script> [a](javascript:alert(1)) snake_case_name");
  EXPECT_EQ(h.find("<script>"), std::string::npos) << h;
  EXPECT_NE(h.find("&lt;script&gt;"), std::string::npos) << h;
  EXPECT_NE(h.find("<a href=\"#\">a</a>"), std::string::npos) << h;
  EXPECT_NE(h.find("snake_case_name"), std::string::npos) << h;  // no emphasis inside a word
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("qt-html-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The JSON data block of a page.
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"qt-data\">";
  const auto a = html.find(open);
  const auto b = html.find("</script>", a);
  EXPECT_NE(a, std::string::npos);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

struct EnvGuard {
  explicit EnvGuard(const std::string& value) { ::setenv("QUADTWIST_ASSETS", value.c_str(), 1); }
  ~EnvGuard() { ::unsetenv("QUADTWIST_ASSETS"); }
};

TEST(HtmlReport, RejectsAFolderThatIsNotAnOutput) {
  TempDir d;
  write(d.path / "notes.txt", "hello");
  try {
    write_report(d.path);
    FAIL() << "expected an InputError";
  } catch (const quadtwist::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a quadtwist output folder"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(d.path / "report.html"));
  EXPECT_THROW(write_report(d.path / "missing"), quadtwist::InputError);
}

TEST(HtmlReport, EmbedsEveryListedColumnOfARunAndCopiesTheLibrary) {
  TempDir d, lib;
  const fs::path run = d.path / "run";
  // Columns a plotted one (x), an unplotted one (vx), gains left empty (a controller without λ)
  // and </script> in the summary text, which must not end the data block.
  write(run / "timeseries.csv",
        "t,x,vx,x_d,lambda1_x\n0,0.5,9,1,\n0.001,0.25,9,1,\n0.002,-1e-3,9,1,\n");
  write(run / "summary.json",
        R"({"controller":"pid","scenario_name":"a</script>b","source":"x","samples_run":3,)"
        R"("status":"ok","metrics":{"axes":{"x":{"rmse":0.5}},"max_tilt_deg":2.5}})");
  write(lib.path / "plotly.min.js", "/* stand-in */");
  const EnvGuard env(lib.path.string());
  std::ostringstream warn;
  const ReportResult r = write_report(run, &warn);
  EXPECT_EQ(r.kind, "run");
  EXPECT_TRUE(r.plotting);
  EXPECT_TRUE(warn.str().empty());
  EXPECT_EQ(read(run / "assets" / "plotly.min.js"), "/* stand-in */");
  const std::string html = read(r.html);
  EXPECT_EQ(r.bytes, html.size());
  EXPECT_NE(html.find("<script src=\"assets/plotly.min.js\"></script>"), std::string::npos);
  EXPECT_NE(html.find("<td>max_tilt_deg</td><td>2.5</td>"), std::string::npos);
  const auto data = page_data(html);
  ASSERT_EQ(data["runs"].size(), 1U);
  const auto& cols = data["runs"][0]["cols"];
  EXPECT_EQ(data["runs"][0]["n"], 3);
  EXPECT_FALSE(cols.contains("vx"));         // not a plotted column
  EXPECT_FALSE(cols.contains("lambda1_x"));  // empty: no gains
  const auto x = decode_float32(cols["x"].get<std::string>());
  ASSERT_EQ(x.size(), 3U);
  EXPECT_EQ(x[0], 0.5F);
  EXPECT_EQ(x[1], 0.25F);
  EXPECT_EQ(x[2], static_cast<float>(-1e-3));
}

TEST(HtmlReport, WithoutTheLibraryWarnsOnceAndKeepsTheTables) {
  TempDir d;
  for (const char* name : {"a", "b"}) {
    write(d.path / name / "summary.json", R"({"status":"ok","metrics":{"energy":{"u1":4}}})");
  }
  const EnvGuard env((d.path / "nowhere").string());
  std::ostringstream warn;
  const ReportResult a = write_report(d.path / "a", &warn);
  const ReportResult b = write_report(d.path / "b", &warn);
  EXPECT_FALSE(a.plotting);
  EXPECT_FALSE(b.plotting);
  // One line for the process, however many pages (a previous test may already have warned).
  const std::string warned = warn.str();
  EXPECT_LE(std::count(warned.begin(), warned.end(), '\n'), 1);
  const std::string html = read(a.html);
  EXPECT_EQ(html.find("<script src="), std::string::npos);
  EXPECT_NE(html.find("<td>energy u1</td><td>4</td>"), std::string::npos);
  EXPECT_FALSE(fs::exists(d.path / "a" / "assets"));
}

TEST(HtmlReport, CampaignKeepsTheDrawnValuesExactlyAndListsWorstFiles) {
  TempDir d;
  write(d.path / "flights.csv",
        "flight,controller,seed,vehicle.mass,initial_state.position[0],status,diverged_at,"
        "success,steady_rmse_p,rmse_p\n"
        "0,astsmc,8187556098638720538,1.120453720583145,0.20599976072553544,ok,,1,0.01,0.1\n");
  write(d.path / "summary.json", R"({"campaign":{"base":"paper-wind","sets":["duration=7"],)"
                                 R"("vary":{"vehicle.mass":{},"initial_state.position":{}}}})");
  write(d.path / "worst" / "astsmc" / "flight-0.yaml", "name: x\n");
  const auto r = write_report(d.path);
  EXPECT_EQ(r.kind, "campaign");
  const auto c = page_data(read(r.html))["campaigns"][0];
  EXPECT_EQ(c["base"], "paper-wind");
  EXPECT_EQ(c["drawn"], nlohmann::json({"vehicle.mass", "initial_state.position[0]"}));
  EXPECT_EQ(c["columns"]["vehicle.mass"][0], "1.120453720583145");
  EXPECT_EQ(c["columns"]["seed"][0], "8187556098638720538");  // beyond double precision
  EXPECT_EQ(c["worst"], nlohmann::json({"worst/astsmc/flight-0.yaml"}));
}

}  // namespace
