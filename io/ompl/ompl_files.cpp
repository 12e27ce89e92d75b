#include "rsec/io/ompl_files.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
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

template <class Sc>
ImportedRoadmapOf<Sc> importPlannerDataImage(const std::string& name, std::span<const std::byte> bytes, const Sc& s) {
  const auto space = ompl_bridge::omplSpace(s.space);
  ArchiveSpace expected{{}, space->getSerializationLength(), spaceDescription(s.space)};
  space->computeSignature(expected.signature);
  const PlannerDataArchive archive = parsePlannerDataArchive(name, bytes, expected);
  ImportedRoadmapOf<Sc> out{typename Sc::Roadmap(s.space.metric())};
  out.archive_vertices = archive.vertexCount();
  out.archive_edges = archive.edges.size();
  const std::unique_ptr<ob::State, std::function<void(ob::State*)>> state(space->allocState(),
                                                                          [&](ob::State* x) { space->freeState(x); });
  // OMPL keeps SO(3) states normalised to its own rounding.
  for (std::size_t i = 0; i < archive.vertexCount(); ++i) {
    space->deserialize(state.get(), archive.state(i).data());
    out.roadmap.addVertex(checkedState(ompl_bridge::fromOmpl(state.get(), s.space), s.space, name, i, 1e-6));
  }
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
template <class G>
void toPlannerData(const G& g, ob::PlannerData& pd) {
  const G c = g.compacted();
  const auto& space = pd.getSpaceInformation();
  std::vector<ob::State*> states;
  for (VertexId v = 0; v < c.idBound(); ++v) {
    states.push_back(space->allocState());
    ompl_bridge::toOmpl(c.state(v), states.back());
    pd.addVertex(ob::PlannerDataVertex(states.back()));
  }
  c.forEachEdge([&](VertexId u, VertexId v, double w) {
    pd.addEdge(u, v, ob::PlannerDataEdge(), ob::Cost(w));
    pd.addEdge(v, u, ob::PlannerDataEdge(), ob::Cost(w));
  });
  pd.decoupleFromPlanner();  // pd clones the states, so ours can go
  for (ob::State* st : states) space->freeState(st);
}

template <class Sc, typename Write>
void exportWith(const std::string& path, const typename Sc::Roadmap& g, const Sc& s, Write write) {
  ob::PlannerData pd(ompl_bridge::omplSpaceFor(s));
  toPlannerData(g, pd);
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
void exportPlannerData(const std::string& path, const typename Sc::Roadmap& g, const Sc& s) {
  exportWith(path, g, s, [](const ob::PlannerData& pd, std::ostream& out) { ob::PlannerDataStorage().store(pd, out); });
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
  template void exportPlannerData(const std::string&, const Sc::Roadmap&, const Sc&);                           \
  template void exportGraphML(const std::string&, const Sc::Roadmap&, const Sc&);
RSEC_OMPL_FILES(Scenario)
RSEC_OMPL_FILES(RobotScenario)
#undef RSEC_OMPL_FILES

}  // namespace rsec
