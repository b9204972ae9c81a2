// The panel's text and files: fitting text into a width, output names that never overwrite, the
// file browser's handling of typed paths, and the Help page's content.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/temp_dir.h"
#include "viewer/file_browser.h"
#include "viewer/help_content.h"
#include "viewer/output_path.h"
#include "viewer/shortcuts.h"
#include "viewer/text_fit.h"

using namespace hcut::view;
namespace fs = std::filesystem;

namespace {
// 7 "pixels" per byte, like a monospace font.
float mono(std::string_view t) { return 7.0f * static_cast<float>(t.size()); }

// A fresh folder inside the test process's own (removed at its exit).
fs::path scratch(const char* name) {
  const fs::path d = hcut::test_support::process_temp_dir("hcut-viewer-") / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(ElideMiddle, FitsAndKeepsBothEnds) {
  EXPECT_EQ(elide_middle("done", 100, mono), "done");
  const std::string msg = "failed: /home/u/models/bad.off: line 12: NaN coordinate in vertex 7";
  const std::string e = elide_middle(msg, 200, mono);
  EXPECT_LE(mono(e), 200.0f);
  EXPECT_NE(e.find("..."), std::string::npos);
  EXPECT_EQ(e.substr(0, 6), "failed");
  EXPECT_EQ(e.substr(e.size() - 3), "x 7");
  EXPECT_GT(mono(e), 200.0f - 2 * 7.0f);  // as long as it can be
  EXPECT_EQ(elide_middle(msg, 10, mono), "...");
}

TEST(ElideMiddle, CutsBetweenCodePoints) {
  const std::string s = "\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9";  // 8 x e-acute
  const std::string e = elide_middle(s, 60, mono);
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i] == '.') continue;
    if ((static_cast<unsigned char>(e[i]) & 0xC0) == 0xC0) {  // a lead byte has its continuation
      ASSERT_LT(i + 1, e.size());
      EXPECT_EQ(static_cast<unsigned char>(e[i + 1]) & 0xC0, 0x80);
    }
  }
}

TEST(UniqueOutputPath, TheSecondSaveDoesNotOverwriteTheFirst) {
  const fs::path d = scratch("unique");
  const fs::path first = unique_output_path(d / "shot.png");
  EXPECT_EQ(first, d / "shot.png");
  std::ofstream(first) << "first";
  const fs::path second = unique_output_path(d / "shot.png");
  EXPECT_EQ(second, d / "shot-2.png");
  std::ofstream(second) << "second";
  EXPECT_EQ(unique_output_path(d / "shot.png"), d / "shot-3.png");
  std::ifstream in(first);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "first");
  fs::remove_all(d);
}

TEST(UniqueOutputPath, RelativeNamesBecomeAbsolute) {
  const fs::path p = unique_output_path("hcut-view-test-no-such-file.png");
  EXPECT_TRUE(p.is_absolute());
  EXPECT_EQ(p.parent_path(), fs::current_path());
}

TEST(FileBrowser, ATypedFolderThatDoesNotExistIsAnError) {
  const fs::path d = scratch("browser");
  std::ofstream(d / "a.off") << "OFF\n";
  fs::create_directory(d / "sub");
  FileBrowser b;
  b.set_directory(d);
  ASSERT_EQ(b.entries().size(), 2u);
  const std::string missing = (d / "no-such-folder").string();
  EXPECT_FALSE(b.enter_path(missing));
  EXPECT_NE(b.error().find(missing), std::string::npos);
  EXPECT_NE(b.error().find("no such file or folder"), std::string::npos);
  EXPECT_EQ(b.directory(), fs::weakly_canonical(d));  // the listing stays
  EXPECT_EQ(b.entries().size(), 2u);
  // A folder is listed (and the error goes), a file is chosen.
  EXPECT_FALSE(b.enter_path((d / "sub").string()));
  EXPECT_TRUE(b.error().empty());
  EXPECT_EQ(b.directory(), fs::weakly_canonical(d / "sub"));
  EXPECT_EQ(b.enter_path((d / "a.off").string()).value_or(""), (d / "a.off").string());
  fs::remove_all(d);
}

TEST(Help, ExplainsTheWorkflowAndEveryColour) {
  std::string workflow, colours;
  for (const HelpEntry& e : help_workflow()) workflow += std::string(e.title) + " " + e.text + "\n";
  for (const HelpEntry& e : help_colours()) colours += std::string(e.title) + " " + e.text + "\n";
  // In order: open, v_s, cut, UV.
  const std::size_t open = workflow.find("Open"), vs = workflow.find("v_s"), cut = workflow.find("Cut"),
                    uv = workflow.find("UV");
  ASSERT_NE(open, std::string::npos);
  ASSERT_NE(vs, std::string::npos);
  ASSERT_NE(cut, std::string::npos);
  ASSERT_NE(uv, std::string::npos);
  EXPECT_LT(open, vs);
  EXPECT_LT(vs, cut);
  EXPECT_LT(cut, uv);
  for (const char* c : {"green", "blue", "red", "yellow", "overlap"})
    EXPECT_NE(colours.find(c), std::string::npos) << c;
  EXPECT_NE(colours.find("Gu et al. 2002"), std::string::npos);
  EXPECT_NE(colours.find("paths-crossing"), std::string::npos);
}
