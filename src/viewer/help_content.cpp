#include "viewer/help_content.h"

#include <array>

namespace hcut::view {
namespace {
constexpr std::array<HelpEntry, 4> kWorkflow{{
    {"1. Open a model",
     "Ctrl+O, the Open... button, a recent file, or drop a file on the window (.off .obj .ply "
     ".stl). The model's genus is shown as soon as it is loaded."},
    {"2. Pick the source v_s",
     "Click the surface (or type a vertex and Compute). The geodesic field from v_s is drawn "
     "at once, first a fast approximate one, then the exact one when ready ('fast (approximate)' "
     "keeps the approximate one for everything): colour = distance, dark lines = isolines."},
    {"3. Cut",
     "With 'cuts + maps' (compute cuts + parameterizations) ticked, both methods then run: the original (Gu et al. "
     "2002, yellow cut) and paths crossing (red cut). Choose a method, or side by side to compare them; "
     "Edges and cuts shows the edge classes the crossing method starts from."},
    {"4. UV",
     "The UV layout (3) shows the cut surface opened into a disk and mapped to a square or a circle; "
     "colour by stretch or checkerboard to judge the map. Export writes the cut mesh with its UVs."},
}};

constexpr std::array<HelpEntry, 9> kColours{{
    {"green", "edge class: the edge has geodesic windows from both of its sides (paths meet there)"},
    {"blue", "edge class: non-propagation, windows stop at the edge without crossing it"},
    {"red (thin)", "E~: the green and blue edges kept after pruning, where shortest paths cross"},
    {"yellow (thin)", "E^: edges next to E~ that close its loops; pale yellow when a cut is shown too"},
    {"yellow (thick)", "the cut of the original method (Gu et al. 2002)"},
    {"red (thick)", "the cut of the paths-crossing method"},
    {"cyan (thick)", "the tree-cotree cut (Eppstein 2003), a reference (choose it in the method lists)"},
    {"magenta (thick)", "the greedy shortest system of loops at v_s (Erickson & Whittlesey 2005), a reference"},
    {"overlaps",
     "an edge in several sets shows each as its own line, the narrower inside the wider "
     "(a blue core in a red line is an edge both blue and in E~); colours never mix"},
}};
}  // namespace

std::span<const HelpEntry> help_workflow() { return kWorkflow; }
std::span<const HelpEntry> help_colours() { return kColours; }

}  // namespace hcut::view
