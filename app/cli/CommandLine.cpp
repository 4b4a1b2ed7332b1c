// SPDX-License-Identifier: GPL-3.0-or-later
// CommandLine: parsing of every option of GaitSym 2014's `gaitsym` (notes section 1): the ones
// implemented, the ones accepted and ignored with a warning, and the ones refused with a reason.
#include "CommandLine.h"

#include "config/StringGrammar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gaitsym {

namespace {

struct DebugName {
    int number;
    const char *name;
    const char *shortName;
};

// GaitSym 2014's numbered debug levels (src/DebugControl.h). The manual calls the XML trace 17,
// so 17 gives the XML trace too; the centre-of-mass trace is reached by its name.
const DebugName kDebugNames[] = {{0, "NoDebug", "none"},
                                 {1, "FitnessDebug", "fitness"},
                                 {2, "MainDebug", "main"},
                                 {3, "MAMuscleDebug", "mamuscle"},
                                 {4, "MAMuscleExtendedDebug", "mamuscleextended"},
                                 {5, "UGMMuscleDebug", "ugmmuscle"},
                                 {6, "DampedSpringDebug", "dampedspring"},
                                 {7, "MuscleDebug", "muscle"},
                                 {8, "MemoryDebug", "memory"},
                                 {9, "SocketDebug", "socket"},
                                 {10, "SimulationDebug", "simulation"},
                                 {11, "CylinderWrapStrapDebug", "cylinderwrap"},
                                 {12, "TwoCylinderWrapStrapDebug", "twocylinderwrap"},
                                 {13, "JointDebug", "joint"},
                                 {14, "ContactDebug", "contact"},
                                 {15, "FacetedObjectDebug", "facetedobject"},
                                 {16, "EnergyPartitionDebug", "energypartition"},
                                 {117, "CentreOfMassDebug", "com"},
                                 {18, "XMLDebug", "xml"},
                                 {19, "MAMuscleCompleteDebug", "mamusclecomplete"},
                                 {20, "ActivationSegmentStateDebug", "activationsegmentstate"},
                                 {21, "UDPDebug", "udp"},
                                 {22, "TCPDebug", "tcp"},
                                 {23, "ModelStateDebug", "modelstate"},
                                 {24, "HingeJointDebug", "hingejoint"},
                                 {25, "StrapDebug", "strap"},
                                 {26, "MAMuscleExtendedDampedDebug", "mamuscleextendeddamped"},
                                 {27, "GLUIDebug", "glui"}};

std::optional<int> debugLevelFromText(const std::string &text)
{
    if (auto n = parseNumber(text)) {
        int v = int(*n);
        if (v != *n || v < 0 || v > 27)
            return std::nullopt;
        return v == 17 ? int(DebugLevel::Xml) : v;
    }
    for (const auto &d : kDebugNames)
        if (iequals(text, d.name) || iequals(text, d.shortName))
            return d.number;
    if (iequals(text, "centreofmass") || iequals(text, "centerofmass"))
        return 117;
    return std::nullopt;
}

} // namespace

std::string debugLevelTable()
{
    std::string s;
    for (const auto &d : kDebugNames) {
        char line[128];
        if (d.number == 117)
            std::snprintf(line, sizeof line, "  -   %-28s (%s; GaitSym 2014's 17)\n", d.name,
                          d.shortName);
        else
            std::snprintf(line, sizeof line, "%3d   %-28s (%s)%s\n", d.number, d.name, d.shortName,
                          d.number == 18 ? " also -d 17, as the manual numbers it" : "");
        s += line;
    }
    return s;
}

std::string helpText()
{
    return R"(Usage: gaitsym [options] [MODEL.xml]
       gaitsym -m TEMPLATE.xml -c GENOME.txt [options]
       gaitsym batch -c TEMPLATE.xml --population P.tsv --out RESULTS.tsv [--jobs N]
       gaitsym optimise -c TEMPLATE.xml --genome START.txt --algorithm NAME --output-dir DIR
Runs a GaitSym model (a GAITSYMODE XML file) and prints its score. The model is given with -c
or as a plain argument; a genome template is filled in from a genome file first.

Subcommands (the first argument; a model file of such a name is given as -c batch or ./batch):
  batch                     evaluate every genome of a population with a genome template,
                            over worker processes or MPI ranks (gaitsym batch --help)
  optimise, optimize        search a genome template's genes for the best score with one of
                            pagmo2's algorithms (gaitsym optimise --help)

Options kept from GaitSym 2014:
  -c,  --config FILE                 the model file (default: the bundled example); with -m,
                                     the genome file
  -m,  --ModelConfigFile FILE        a genome template: its [[expressions]] are filled in
                                     from the genome file given with -c (docs/batch.md)
  -s,  --score FILE                  write the score as one little-endian 8-byte double
  -g,  --graphicsRoot DIR            folder searched first for mesh files
  -d,  --debug N|NAME                debug output on stderr (see the table below)
  -df, --debugFunctionFilter NAME    restrict debug output to a function name
  -dn, --debugNameFilter NAME        restrict debug output to an element ID
  -on, --outputName ID               write ID.dump for every element with that ID (repeatable)
  -r,  --runTimeLimit S              wall-clock limit in seconds (0: none)
  -ST, --simulationTimeLimit S       replaces GLOBAL TimeLimit after loading
  -M,  --outputModelStateFile FILE   model state file name (default ModelState.xml)
  -t,  --outputModelStateAtTime T    write the model state when the time reaches T (> 0)
  -T,  --outputModelStateAtCycle X   write the model state at X cycles of the cyclic drivers
  -U,  --MungeModelState             model state relative to the DistanceTravelledBodyID body
  -u,  --MungeRotation               with -U, also turn the path to face +X
  -e,  --ModelStateWorld             model state in world coordinates (default: relative)
  -K,  --outputKinematics FILE       write body poses before every step (see -S)
  -S,  --displaySkip N               a kinematics row every N steps (default 1)
  -J,  --inputKinematics FILE        replay recorded poses instead of simulating
  -N,  --NewStylePositionInputs      start reading with OldStyleInputs="false"
  -q,  --quiet                       print nothing
  -h,  --help                        this help
       --version                     program and library versions
GLOBAL's output settings override -t, -T, -U and -J as in GaitSym 2014, but the file names
given here (-M, -K) win over GLOBAL's; -ST is applied after loading. Window, camera, network and warehouse options of GaitSym 2014 are accepted and
ignored with a warning (see docs/cli.md); -W, -f and -D set the pictures' camera.

Options new in this version:
  --check                   read and build the model, print every diagnostic and the
                            plausibility warnings (docs/cli.md), do not run
  --strict                  treat warnings as errors (notes stay notes)
  --ignore-warning NAME     silence a plausibility check (repeatable; as IOCONTROL
                            IgnoreWarnings): hinge-no-stops, implausible-density,
                            inertia-vs-mesh, anchor-far, attachment-far, outside-bounds,
                            no-contacts, below-floor, undriven-muscles
  --plausible-density MIN,MAX  implausible-density's range (default 100,20000 kg/m^3)
  --inertia-mesh-factor F   inertia-vs-mesh: largest ratio of moments (default 20)
  --anchor-distance F       anchor-far: body sizes from the body (default 1)
  --attachment-distance F   attachment-far: body sizes from the body (default 1)
  --floor-depth M           below-floor: deepest a contact geom starts (default 0.01)
  --corrections LIST        corrections of GaitSym 2014's computations to apply, overriding
                            GLOBAL Corrections: none (the default: GaitSym 2014's numbers),
                            all, or names separated by commas or spaces (docs/compatibility.md)
  --output-dir DIR          write dumps, the model state and the score into DIR
  --allow-model-paths       let the model file name files to write (GLOBAL
                            OutputModelStateFilename, OutputKinematicsFile) outside the
                            output folder: absolute, through .. or through symbolic links.
                            Without it such a model is refused before it runs
  --genome FILE             fill in the genome template given with -c from this genome
                            file (the same as -m TEMPLATE -c FILE; docs/batch.md)
  --continue-time           start at the model state's STATE SimulationTime
  --summary FILE.json       write a machine-readable summary of the run
  --max-file-size BYTES     largest model file read (default 268435456)
  --max-elements N          most elements in a file (default 1000000)
  --max-numbers N           most numbers in one attribute (default 10000000)
  --max-name-length BYTES   longest element or attribute name (default 256)
  --max-id-length BYTES     longest ID or reference to an ID (default 256)
  --max-value-length BYTES  longest attribute value (default 67108864)
  --max-mesh-size BYTES     largest mesh file read for Density (default 536870912)
  --max-mesh-vertices N     most vertices in a mesh file (default 10000000)
  --max-mesh-triangles N    most triangles in a mesh file (default 20000000)
  --sanity-tolerance T      tolerance of the IOCONTROL left/right check (default 1e-9)

Pictures (drawn offscreen through OSMesa; no display needed):
  --frames DIR              numbered PNG frames at fixed simulation-time intervals
  --fps N                   frames per simulated second (default 30)
  --size WxH                frame size in pixels (default 1280x720); also -W W H
  --snapshot TIME FILE.png  one picture at that simulation time (repeatable)
  --movie FILE.mp4          a movie, streamed to ffmpeg (which must be installed)
  -f,  --fieldOfView DEG    vertical field of view (default 5, as GaitSym 2014)
  -D,  --cameraDistance M   distance from the target (default: the model fills the frame)
  --azimuth DEG             0: side view from -Y (default); 90: from the front (+X)
  --elevation DEG           0: level (default); 90: from above
  --target X Y Z            the point looked at (default: the model's centre)
  --track none|x|full       follow the INTERFACE TrackBodyID body: its X (default when it
                            exists, as GaitSym 2014), or all of it
  --track-offset M          added to the followed X
  --wireframe               bodies as wireframes
  --body-colour RRGGBB      body colour in hexadecimal (default e8dec8, ivory)
  --no-shadows              no shadows on the floor

Debug levels:
)" + debugLevelTable();
}

namespace {

// The input limit that option `name` sets, or nullptr when it is not a limit option.
std::int64_t *inputLimit(CommandLineOptions &o, const std::string &name)
{
    if (name == "--max-file-size")
        return &o.limits.maxFileBytes;
    if (name == "--max-elements")
        return &o.limits.maxElements;
    if (name == "--max-numbers")
        return &o.limits.maxNumbersPerAttribute;
    if (name == "--max-name-length")
        return &o.limits.maxNameLength;
    if (name == "--max-id-length")
        return &o.limits.maxIdLength;
    if (name == "--max-value-length")
        return &o.limits.maxValueLength;
    if (name == "--max-mesh-size")
        return &o.meshLimits.maxFileBytes;
    if (name == "--max-mesh-vertices")
        return &o.meshLimits.maxVertices;
    if (name == "--max-mesh-triangles")
        return &o.meshLimits.maxTriangles;
    return nullptr;
}

} // namespace

CommandLineResult parseCommandLine(const std::vector<std::string> &args)
{
    CommandLineResult result;
    CommandLineOptions &o = result.options;
    auto fail = [&](const std::string &message) {
        result.action = CommandLineResult::Error;
        result.message = message;
        return result;
    };

    std::string cameraOption; // the last camera or frame-size option given
    std::string templateFile; // -m: then -c is the genome, as in GaitSym 2014
    // A first argument that is exactly a subcommand word is a subcommand.
    // (main() runs the subcommands before it gets here.)
    if (!args.empty() && (args[0] == "batch" || args[0] == "optimise" || args[0] == "optimize"))
        return fail("gaitsym " + args[0] + " is a subcommand (a model file named " + args[0] +
                    " is given as -c " + args[0] + " or ./" + args[0] + ")");
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        auto is = [&](const char *shortName, const char *longName) {
            return a == shortName || a == longName;
        };
        // The value after option a; false if there is none.
        std::string value;
        auto take = [&](const char *what) {
            if (i + 1 >= args.size())
                return false;
            value = args[++i];
            (void)what;
            return true;
        };
        auto number = [&](double &out) {
            auto v = parseNumber(value);
            if (!v)
                return false;
            out = *v;
            return true;
        };

        if (is("-h", "--help") || a == "-?") {
            result.action = CommandLineResult::Help;
            return result;
        } else if (a == "--version") {
            result.action = CommandLineResult::Version;
            return result;
        } else if (is("-c", "--config")) {
            if (!take("file"))
                return fail(a + " needs a model file name");
            o.configFile = value;
        } else if (is("-s", "--score")) {
            if (!take("file"))
                return fail(a + " needs a score file name");
            o.scoreFile = value;
        } else if (is("-g", "--graphicsRoot")) {
            if (!take("folder"))
                return fail(a + " needs a folder");
            o.graphicsRoot = value;
        } else if (is("-d", "--debug")) {
            if (!take("level"))
                return fail(a + " needs a debug level (a number or a name; see --help)");
            auto level = debugLevelFromText(value);
            if (!level)
                return fail("unknown debug level \"" + value + "\" (see --help for the list)");
            o.debugLevels.push_back(*level);
            o.debugLevel = *level;
        } else if (is("-df", "--debugFunctionFilter")) {
            if (!take("name"))
                return fail(a + " needs a function name");
            o.debugFunctionFilter = value;
        } else if (is("-dn", "--debugNameFilter")) {
            if (!take("name"))
                return fail(a + " needs an element ID");
            o.debugNameFilter = value;
        } else if (is("-on", "--outputName")) {
            if (!take("ID"))
                return fail(a + " needs an element ID");
            o.outputNames.push_back(value);
        } else if (is("-r", "--runTimeLimit")) {
            if (!take("s") || !number(o.runTimeLimit) || o.runTimeLimit < 0)
                return fail(a + " needs a wall-clock time in seconds (0 or more)");
        } else if (is("-ST", "--simulationTimeLimit")) {
            double v = 0;
            if (!take("s") || !number(v) || v < 0)
                return fail(a + " needs a simulation time in seconds (0 or more)");
            o.simulationTimeLimit = v;
        } else if (is("-M", "--outputModelStateFile")) {
            if (!take("file"))
                return fail(a + " needs a file name");
            o.modelState.fileName = value;
            o.modelStateNamedByUser = true;
        } else if (is("-t", "--outputModelStateAtTime")) {
            if (!take("t") || !number(o.modelState.atTime))
                return fail(a + " needs a time in seconds");
        } else if (is("-T", "--outputModelStateAtCycle")) {
            if (!take("x") || !number(o.modelState.atCycle))
                return fail(a + " needs a number of cycles");
        } else if (is("-U", "--MungeModelState")) {
            o.modelState.form = ModelStateForm::Munged;
        } else if (is("-u", "--MungeRotation")) {
            o.modelState.mungeRotation = true;
        } else if (is("-e", "--ModelStateWorld")) {
            if (o.modelState.form != ModelStateForm::Munged)
                o.modelState.form = ModelStateForm::World;
        } else if (is("-N", "--NewStylePositionInputs")) {
            o.newStyleInputs = true;
        } else if (is("-q", "--quiet")) {
            o.quiet = true;
        } else if (is("-S", "--displaySkip")) {
            double v = 0;
            if (!take("n") || !number(v) || v < 1)
                return fail(a + " needs a whole number of steps (1 or more)");
            o.displaySkip = int(v);
        } else if (is("-K", "--outputKinematics")) {
            if (!take("file"))
                return fail(a + " needs a file name");
            o.kinematicsOutput = value;
        } else if (is("-J", "--inputKinematics")) {
            if (!take("file"))
                return fail(a + " needs a file name");
            o.kinematicsInput = value;
        } else if (a == "--summary") {
            if (!take("file"))
                return fail(a + " needs a file name");
            o.summaryFile = value;
        } else if (is("-m", "--ModelConfigFile")) {
            if (!take("file"))
                return fail(a + " needs a genome template file name");
            templateFile = value;
        } else if (a == "--genome") {
            if (!take("file"))
                return fail(a + " needs a genome file name");
            o.genomeFile = value;
        } else if (is("-w", "--windowSize")) {
            if (i + 2 >= args.size())
                return fail(a + " needs a width and a height");
            i += 2;
            result.warnings.push_back(a + " is the window size of GaitSym 2014's GLUT viewer; "
                                          "ignored (the frame size is -W or --size)");
        } else if (is("-W", "--framGrabWindowSize") || a == "--frameGrabWindowSize") {
            double w = 0, h = 0;
            if (i + 2 >= args.size() || !(value = args[i + 1], number(w)) ||
                !(value = args[i + 2], number(h)) || w < 1 || h < 1 || w != std::floor(w) ||
                h != std::floor(h))
                return fail(a + " needs a width and a height in pixels, e.g. " + a + " 1280 720");
            i += 2;
            o.frames.width = int(w);
            o.frames.height = int(h);
            cameraOption = a;
        } else if (a == "--size") {
            int w = 0, h = 0;
            char extra = 0;
            if (!take("WxH") || std::sscanf(value.c_str(), "%dx%d%c", &w, &h, &extra) != 2 ||
                w < 1 || h < 1)
                return fail(a + " needs a frame size in pixels as WIDTHxHEIGHT, e.g. 1280x720");
            o.frames.width = w;
            o.frames.height = h;
            cameraOption = a;
        } else if (is("-f", "--fieldOfView")) {
            double v = 0;
            if (!take("degrees") || !number(v) || !(v > 0 && v < 180))
                return fail(a + " needs a field of view in degrees (between 0 and 180)");
            o.frames.fieldOfView = v;
            cameraOption = a;
        } else if (is("-D", "--cameraDistance")) {
            double v = 0;
            if (!take("m") || !number(v) || !(v > 0))
                return fail(a + " needs a camera distance greater than zero");
            o.frames.distance = v;
            cameraOption = a;
        } else if (a == "--azimuth" || a == "--elevation") {
            double v = 0;
            if (!take("degrees") || !number(v))
                return fail(a + " needs an angle in degrees");
            (a == "--azimuth" ? o.frames.azimuth : o.frames.elevation) = v;
            cameraOption = a;
        } else if (a == "--target") {
            double x = 0, y = 0, z = 0;
            if (i + 3 >= args.size() || !(value = args[i + 1], number(x)) ||
                !(value = args[i + 2], number(y)) || !(value = args[i + 3], number(z)))
                return fail(a + " needs three numbers: the point the camera looks at");
            i += 3;
            o.frames.target = Eigen::Vector3d(x, y, z);
            cameraOption = a;
        } else if (a == "--track") {
            if (!take("mode") || (value != "none" && value != "x" && value != "full"))
                return fail(a + " needs none, x (follow the TrackBodyID body's X, as GaitSym "
                                "2014) or full (follow the body)");
            o.frames.tracking = value;
            cameraOption = a;
        } else if (a == "--track-offset") {
            if (!take("m") || !number(o.frames.trackingOffset))
                return fail(a + " needs a distance in metres");
        } else if (a == "--frames") {
            if (!take("folder"))
                return fail(a + " needs a folder for the PNG frames");
            o.frames.framesFolder = value;
        } else if (a == "--fps") {
            if (!take("n") || !number(o.frames.fps) || !(o.frames.fps > 0))
                return fail(a + " needs a frame rate greater than zero (frames per simulated "
                                "second)");
        } else if (a == "--snapshot") {
            double t = 0;
            if (i + 2 >= args.size() || !(value = args[i + 1], number(t)) || t < 0)
                return fail(a + " needs a time (0 or more) and a PNG file name");
            o.frames.snapshots.emplace_back(t, args[i + 2]);
            i += 2;
        } else if (a == "--movie") {
            if (!take("file"))
                return fail(a + " needs a movie file name, e.g. run.mp4");
            o.frames.movieFile = value;
        } else if (a == "--wireframe") {
            o.frames.wireframe = true;
        } else if (a == "--body-colour" || a == "--body-color") {
            o.frames.bodyColour = take("colour") ? parseHexColour(value) : std::nullopt;
            if (!o.frames.bodyColour)
                return fail(a + " needs a colour as six hexadecimal digits RRGGBB, e.g. e8dec8");
        } else if (a == "--no-shadows") {
            o.frames.shadows = false;
        } else if (is("-L", "--hostList") || is("-v", "--Server") ||
                   is("-R", "--redundancyPercent")) {
            if (!take("value"))
                return fail(a + " needs a value");
            result.warnings.push_back(a + " is an option of GaitSym 2014's network builds; "
                                          "ignored");
        } else if (is("-H", "--outputWarehouse") || is("-IW", "--InputWarehouse") ||
                   is("-OW", "--outputModelStateAtWarehouseDistance") ||
                   is("-WF", "--warehouseFailDistanceAbort")) {
            if (!take("value"))
                return fail(a + " needs a value");
            result.warnings.push_back(a + " is a warehouse option (a stub in GaitSym 2014); "
                                          "ignored");
        } else if (is("-O", "--NewStylePositionOutputs")) {
            result.warnings.push_back(a + " had no effect in GaitSym 2014; ignored");
        } else if (a == "--check") {
            o.check = true;
        } else if (a == "--strict") {
            o.strict = true;
        } else if (a == "--corrections") {
            if (!take("list"))
                return fail(a + " needs a list of corrections (none, all or names from " +
                            knownCorrectionNames() + ")");
            std::string error;
            auto set = parseCorrections(value, error);
            if (!set)
                return fail(a + ": " + error);
            o.corrections = *set;
        } else if (a == "--continue-time") {
            o.continueTime = true;
        } else if (a == "--sanity-tolerance") {
            double v = 0;
            if (!take("t") || !number(v) || v < 0)
                return fail(a + " needs a tolerance (0 or more)");
            o.sanityTolerance = v;
        } else if (a == "--ignore-warning") {
            if (!take("name"))
                return fail(a + " needs a warning name");
            std::string unknown;
            const auto names = checkNameList(value, unknown);
            if (!unknown.empty())
                return fail(a + ": unknown warning name \"" + unknown + "\"; expected one of " +
                            checkNamesText());
            o.ignoredWarnings.insert(o.ignoredWarnings.end(), names.begin(), names.end());
        } else if (a == "--plausible-density") {
            std::string list = take("min,max") ? value : std::string();
            std::replace(list.begin(), list.end(), ',', ' ');
            const auto parts = tokenize(list);
            const auto lo = parts.size() == 2 ? parseNumber(parts[0]) : std::nullopt;
            const auto hi = parts.size() == 2 ? parseNumber(parts[1]) : std::nullopt;
            if (!lo || !hi || !(*lo > 0) || !(*hi > *lo) || !std::isfinite(*hi))
                return fail(a + " needs two densities MIN,MAX in kg/m^3 with 0 < MIN < MAX");
            o.plausibility.minDensity = *lo;
            o.plausibility.maxDensity = *hi;
        } else if (a == "--inertia-mesh-factor") {
            if (!take("f") || !number(o.plausibility.inertiaMeshFactor) ||
                !(o.plausibility.inertiaMeshFactor >= 1))
                return fail(a + " needs a factor of 1 or more");
        } else if (a == "--anchor-distance" || a == "--attachment-distance") {
            double &v = a == "--anchor-distance" ? o.plausibility.anchorDistance
                                                 : o.plausibility.attachmentDistance;
            if (!take("f") || !number(v) || !(v >= 0))
                return fail(a + " needs a number of body sizes (0 or more)");
        } else if (a == "--floor-depth") {
            if (!take("m") || !number(o.plausibility.floorDepth) ||
                !(o.plausibility.floorDepth >= 0))
                return fail(a + " needs a depth in metres (0 or more)");
        } else if (a == "--allow-model-paths") {
            o.allowModelPaths = true;
        } else if (a == "--output-dir") {
            if (!take("folder"))
                return fail(a + " needs a folder");
            o.outputDirectory = value;
        } else if (std::int64_t *limit = inputLimit(o, a)) {
            double v = 0;
            // Up to 2^62: the limits are 64-bit counts, and larger values are not limits.
            if (!take("n") || !number(v) || v < 1 || v > 4.6e18)
                return fail(a + " needs a positive whole number");
            *limit = std::int64_t(v);
        } else if (!a.empty() && a[0] != '-') {
            // A plain argument is the model file, as with -c.
            if (!o.configFile.empty())
                return fail("two model files given: \"" + o.configFile + "\" and \"" + a + "\"");
            o.configFile = a;
        } else {
            return fail("unrecognised option \"" + a + "\"; try 'gaitsym --help'");
        }
    }
    // GaitSym 2014's form, -m TEMPLATE -c GENOME, is read as -c TEMPLATE --genome GENOME.
    if (!templateFile.empty()) {
        if (!o.genomeFile.empty())
            return fail("give the genome either as -m TEMPLATE -c GENOME (GaitSym 2014's form) "
                        "or as -c TEMPLATE --genome GENOME, not both");
        if (o.configFile.empty())
            return fail("-m names a genome template; give the genome file with -c GENOME, as "
                        "GaitSym 2014's scripts do (gaitsym -m template.xml -c genome.txt)");
        o.genomeFile = o.configFile;
        o.configFile = templateFile;
    } else if (!o.genomeFile.empty() && o.configFile.empty()) {
        return fail("--genome needs the genome template as -c TEMPLATE");
    }
    if (!cameraOption.empty() && !o.frames.wanted())
        result.warnings.push_back(cameraOption + " places the camera of --frames, --snapshot and "
                                                 "--movie, and none of them was given");
    return result;
}

} // namespace gaitsym
