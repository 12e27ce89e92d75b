#include "rsec/io/ompl_files.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <charconv>
#include <cstring>
#include <type_traits>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/io/atomic_file.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/io/errors.h"
#include "rsec/io/moveit_state_space.h"
#include "rsec/io/planner_data_archive.h"
#include "rsec/io/read_file.h"

namespace rsec {

namespace ob = ompl::base;

namespace {

// `tolerance`: how far from 1 the quaternion's norm may be before it is normalised.
State checkedState(State out, const SE3Space&, const std::string& path, std::size_t index, double tolerance) {
  const double n = out.q.norm();
  if (!out.t.allFinite() || !std::isfinite(n) || std::fabs(n - 1) > tolerance)
    throw InputError(path, "vertex " + std::to_string(index), "not a finite SE(3) state with a unit quaternion");
  out.q.normalize();
  return out;
}

JointState checkedState(JointState out, const JointSpace&, const std::string& path, std::size_t index, double) {
  if (!out.allFinite()) throw InputError(path, "vertex " + std::to_string(index), "a joint value is not finite");
  return out;
}

std::string spaceDescription(const SE3Space&) { return "SE(3)"; }
std::string spaceDescription(const JointSpace& j) {
  return "R" + std::to_string(j.dimension()) + ", the robot's " + std::to_string(j.dimension()) + " joints";
}

// A state from OMPL's real values (copyToReals' order, as printGraphML writes them).
std::size_t realCount(const SE3Space&) { return 7; }
std::size_t realCount(const JointSpace& j) { return static_cast<std::size_t>(j.dimension()); }
std::string realsLayout(const SE3Space&) { return "x,y,z,qx,qy,qz,qw (an SE(3) state)"; }
std::string realsLayout(const JointSpace& j) { return std::to_string(j.dimension()) + " comma-separated joint values"; }
State fromReals(const std::vector<double>& x, const SE3Space&) {
  State s;
  s.t = {x[0], x[1], x[2]};
  s.q = Eigen::Quaterniond(x[6], x[3], x[4], x[5]);
  return s;
}
JointState fromReals(const std::vector<double>& x, const JointSpace&) {
  return Eigen::Map<const JointState>(x.data(), static_cast<Eigen::Index>(x.size()));
}

// Adds each edge once (u < v or v < u, either direction) and counts the
// stored weights that differ from our metric.
template <class G>
void addImportedEdge(BasicImportedRoadmap<G>& out, VertexId u, VertexId v, double stored, double tolerance) {
  if (!out.roadmap.addEdge(u, v)) return;  // the reverse direction, or a self-loop
  const double ours = out.roadmap.distance(out.roadmap.state(u), out.roadmap.state(v));
  out.weights_changed += std::fabs(stored - ours) > tolerance * std::max(1.0, ours);
}

}  // namespace

namespace {

ArchiveSpace archiveSpaceOf(const ob::StateSpace& space, std::string description) {
  ArchiveSpace a{{}, space.getSerializationLength(), std::move(description)};
  space.computeSignature(a.signature);
  return a;
}

// The spaces an archive may be written for: OMPL's of the scenario, and for
// a robot also MoveIt's layout of its joints.
std::vector<ArchiveSpace> acceptedSpaces(const SE3Space& s) { return {archiveSpaceOf(*ompl_bridge::omplSpace(s), spaceDescription(s))}; }
std::vector<ArchiveSpace> acceptedSpaces(const JointSpace& j) {
  const auto n = static_cast<unsigned>(j.dimension());
  return {archiveSpaceOf(*ompl_bridge::omplSpace(j), spaceDescription(j)),
          archiveSpaceOf(MoveItLayoutSpace(n), "MoveIt's ModelBasedStateSpace of " + std::to_string(n) + " variables")};
}

// What reads the archive's stored states: OMPL's own SE3StateSpace (made
// once, with one state to deserialize into), or a robot's doubles after
// MoveIt's tag when the archive is in MoveIt's layout.
auto stateReader(const SE3Space& s) {
  const auto space = ompl_bridge::omplSpace(s);
  const std::shared_ptr<ob::State> st(space->allocState(), [space](ob::State* x) { space->freeState(x); });
  return [space, st, &s](const PlannerDataArchive& a, std::size_t i) {
    space->deserialize(st.get(), a.state(i).data());
    return ompl_bridge::fromOmpl(st.get(), s);
  };
}
auto stateReader(const JointSpace& j) {
  return [&j](const PlannerDataArchive& a, std::size_t i) {
    const std::size_t skip = a.layout == 1 ? sizeof(int) : 0;  // MoveIt's tag
    JointState q(j.dimension());
    std::memcpy(q.data(), a.state(i).data() + skip, static_cast<std::size_t>(j.dimension()) * sizeof(double));
    return q;
  };
}

}  // namespace

template <class Sc>
ImportedRoadmapOf<Sc> importPlannerDataImage(const std::string& name, std::span<const std::byte> bytes, const Sc& s) {
  const PlannerDataArchive archive = parsePlannerDataArchive(name, bytes, acceptedSpaces(s.space));
  ImportedRoadmapOf<Sc> out{typename Sc::Roadmap(s.space.metric())};
  out.archive_vertices = archive.vertexCount();
  out.archive_edges = archive.edges.size();
  out.moveit_layout = std::is_same_v<Sc, RobotScenario> && archive.layout == 1;
  // OMPL keeps SO(3) states normalised to its own rounding.
  const auto stateOf = stateReader(s.space);
  for (std::size_t i = 0; i < archive.vertexCount(); ++i)
    out.roadmap.addVertex(checkedState(stateOf(archive, i), s.space, name, i, 1e-6));
  for (const auto& e : archive.edges) addImportedEdge(out, e.from, e.to, e.weight, 1e-9);
  return out;
}

template <class Sc>
ImportedRoadmapOf<Sc> importPlannerData(const std::string& path, const Sc& s) {
  const std::string bytes = readFile(path);
  return importPlannerDataImage(path, std::as_bytes(std::span(bytes)), s);
}

namespace {

struct GraphMLNode {
  std::string coords;
};
struct GraphMLEdge {
  double weight = 0;
};
using GraphMLGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, GraphMLNode, GraphMLEdge>;

// Boost's XML parser recurses per element and expands what a DTD declares,
// so the text is scanned first: no DTD, a depth that GraphML needs (OMPL's
// is 3 deep), every tag closed. Returns the number of <node> elements, which
// must be the number of vertices Boost makes (a repeated id, or an edge to an
// undeclared node, would make another).
std::size_t xmlNodeElements(const std::string& name, std::string_view text) {
  constexpr std::size_t kMaxDepth = 16;
  const auto skipPast = [&](std::size_t at, std::string_view end, const char* what) {
    const std::size_t found = text.find(end, at);
    if (found == std::string_view::npos) throw InputError(name, "offset " + std::to_string(at), std::string("not GraphML: unterminated ") + what);
    return found + end.size();
  };
  std::size_t depth = 0, nodes = 0;
  for (std::size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at)) {
    const std::string_view rest = text.substr(at);
    if (rest.starts_with("<!--")) at = skipPast(at, "-->", "comment");
    else if (rest.starts_with("<![CDATA[")) at = skipPast(at, "]]>", "CDATA section");
    else if (rest.starts_with("<?")) at = skipPast(at, "?>", "processing instruction");
    else if (rest.starts_with("<!"))
      throw InputError(name, "offset " + std::to_string(at),
                       "a document type declaration or entity: OMPL's GraphML has none, and rsec does not read them");
    else {
      const std::size_t close = skipPast(at, ">", "tag");
      if (rest.starts_with("</")) depth -= depth > 0;
      else if (text[close - 2] != '/' && ++depth > kMaxDepth)
        throw InputError(name, "offset " + std::to_string(at), "elements nested deeper than " + std::to_string(kMaxDepth));
      if (rest.starts_with("<node") && rest.size() > 5 && (std::isspace(static_cast<unsigned char>(rest[5])) || rest[5] == '>' || rest[5] == '/'))
        ++nodes;
      at = close;
    }
  }
  return nodes;
}

template <class Space>
typename Space::State parseCoords(const std::string& text, const Space& space, const std::string& path, std::size_t index) {
  std::vector<double> x(realCount(space));
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto [next, ec] = std::from_chars(p, end, x[i]);
    if (ec != std::errc{} || (i + 1 < x.size() ? next == end || *next != ',' : next != end))
      throw InputError(path, "node " + std::to_string(index) + ": coords",
                       "expected " + realsLayout(space) + ", got '" + text.substr(0, 80) + "'");
    p = next + 1;
  }
  // 6 significant digits leave up to ~4e-6 of error per component.
  return checkedState(fromReals(x, space), space, path, index, 1e-4);
}

}  // namespace

template <class Sc>
ImportedRoadmapOf<Sc> importGraphMLImage(const std::string& name, std::string_view text, const Sc& s) {
  const std::size_t declared = xmlNodeElements(name, text);
  std::istringstream in{std::string(text)};
  GraphMLGraph g;
  boost::dynamic_properties dp(boost::ignore_other_properties);
  dp.property("coords", boost::get(&GraphMLNode::coords, g));
  dp.property("weight", boost::get(&GraphMLEdge::weight, g));
  try {
    boost::read_graphml(in, g, dp);
  } catch (const std::exception& e) {
    throw InputError(name, "", std::string("not GraphML as OMPL's printGraphML writes it: ") + e.what());
  }
  ImportedRoadmapOf<Sc> out{typename Sc::Roadmap(s.space.metric())};
  out.archive_vertices = boost::num_vertices(g);
  out.archive_edges = boost::num_edges(g);
  if (out.archive_vertices != declared)
    throw InputError(name, "", std::to_string(declared) + " <node> elements make " + std::to_string(out.archive_vertices) +
                                   " vertices: repeated node ids, or edges to undeclared nodes");
  for (std::size_t v = 0; v < out.archive_vertices; ++v) out.roadmap.addVertex(parseCoords(g[v].coords, s.space, name, v));
  for (const auto e : boost::make_iterator_range(boost::edges(g)))
    addImportedEdge(out, static_cast<VertexId>(boost::source(e, g)), static_cast<VertexId>(boost::target(e, g)),
                    g[e].weight, 1e-4);
  return out;
}

template <class Sc>
ImportedRoadmapOf<Sc> importGraphML(const std::string& path, const Sc& s) {
  return importGraphMLImage(path, readFile(path), s);
}

namespace {

// The roadmap as OMPL PlannerData, in compacted id order, weights our distances.
template <class G, class ToOmpl>
void toPlannerData(const G& g, ob::PlannerData& pd, ToOmpl toOmpl) {
  const G c = g.compacted();
  const auto& space = pd.getSpaceInformation();
  std::vector<ob::State*> states;
  for (VertexId v = 0; v < c.idBound(); ++v) {
    states.push_back(space->allocState());
    toOmpl(c.state(v), states.back());
    pd.addVertex(ob::PlannerDataVertex(states.back()));
  }
  c.forEachEdge([&](VertexId u, VertexId v, double w) {
    pd.addEdge(u, v, ob::PlannerDataEdge(), ob::Cost(w));
    pd.addEdge(v, u, ob::PlannerDataEdge(), ob::Cost(w));
  });
  pd.decoupleFromPlanner();  // pd clones the states, so ours can go
  for (ob::State* st : states) space->freeState(st);
}

// The space information a file is written for: the scenario's OMPL space,
// or MoveIt's layout of a robot's joints.
template <class Sc>
ob::SpaceInformationPtr exportSpace(const Sc& s, bool moveit) {
  if constexpr (std::is_same_v<Sc, RobotScenario>)
    if (moveit) return std::make_shared<ob::SpaceInformation>(std::make_shared<MoveItLayoutSpace>(s.space.dimension()));
  return ompl_bridge::omplSpaceFor(s);
}

template <class Sc, typename Write>
void exportWith(const std::string& path, const typename Sc::Roadmap& g, const Sc& s, Write write, bool moveit = false) {
  ob::PlannerData pd(exportSpace(s, moveit));
  toPlannerData(g, pd, [&](const typename Sc::State& q, ob::State* out) {
    if constexpr (std::is_same_v<Sc, RobotScenario>)
      if (moveit) {
        std::memcpy(out->as<MoveItLayoutSpace::StateType>()->values, q.data(), static_cast<std::size_t>(q.size()) * sizeof(double));
        out->as<MoveItLayoutSpace::StateType>()->tag = -1;
        return;
      }
    ompl_bridge::toOmpl(q, out);
  });
  AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    write(pd, out);
    if (!out.flush()) throw OutputError(path, "write failed");
  }
  file.commit();
}

}  // namespace

template <class Sc>
void exportPlannerData(const std::string& path, const typename Sc::Roadmap& g, const Sc& s, bool moveit_layout) {
  if (moveit_layout && !std::is_same_v<Sc, RobotScenario>)
    throw SettingsError("--moveit: MoveIt's layout is a robot's; this roadmap is a rigid body's");
  exportWith(
      path, g, s, [](const ob::PlannerData& pd, std::ostream& out) { ob::PlannerDataStorage().store(pd, out); },
      moveit_layout);
}

template <class Sc>
void exportGraphML(const std::string& path, const typename Sc::Roadmap& g, const Sc& s) {
  exportWith(path, g, s, [](const ob::PlannerData& pd, std::ostream& out) { pd.printGraphML(out); });
}

#define RSEC_OMPL_FILES(Sc)                                                                                      \
  template ImportedRoadmapOf<Sc> importPlannerData(const std::string&, const Sc&);                              \
  template ImportedRoadmapOf<Sc> importPlannerDataImage(const std::string&, std::span<const std::byte>, const Sc&); \
  template ImportedRoadmapOf<Sc> importGraphML(const std::string&, const Sc&);                                  \
  template ImportedRoadmapOf<Sc> importGraphMLImage(const std::string&, std::string_view, const Sc&);            \
  template void exportPlannerData(const std::string&, const Sc::Roadmap&, const Sc&, bool);                     \
  template void exportGraphML(const std::string&, const Sc::Roadmap&, const Sc&);
RSEC_OMPL_FILES(Scenario)
RSEC_OMPL_FILES(RobotScenario)
#undef RSEC_OMPL_FILES

}  // namespace rsec
