#include "rsec/io/ompl_files.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <charconv>
#include <filesystem>
#include <fstream>

#include "rsec/core/ompl_bridge.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"

namespace rsec {

namespace ob = ompl::base;

namespace {

// OMPL reports a failed load through its log, not to the caller: collect the
// errors while loading, and keep its other messages quiet.
class CapturedOmplErrors : public ompl::msg::OutputHandler {
 public:
  CapturedOmplErrors() : previous_(ompl::msg::getOutputHandler()) { ompl::msg::useOutputHandler(this); }
  ~CapturedOmplErrors() override { ompl::msg::useOutputHandler(previous_); }
  CapturedOmplErrors(const CapturedOmplErrors&) = delete;
  CapturedOmplErrors& operator=(const CapturedOmplErrors&) = delete;
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    if (level >= ompl::msg::LOG_ERROR && first_.empty()) first_ = text;
  }
  const std::string& first() const { return first_; }

 private:
  ompl::msg::OutputHandler* previous_;
  std::string first_;
};

// Reads the whole archive once before OMPL does, so that OMPL's own load
// never meets a bad one: Boost would try to read as many vertices as a
// corrupt count says, and PlannerDataStorage::loadVertices leaks the states
// it has allocated when the archive ends early.
class CheckedStorage : public ob::PlannerDataStorage {
 public:
  void check(const std::string& path, const ob::StateSpace& space) const {
    std::ifstream in(path, std::ios::binary);
    // Boost's binary archives open with their signature: the length 22 (a
    // 64-bit little-endian size), then "serialization::archive".
    static constexpr char kBoostSignature[] = "\x16\0\0\0\0\0\0\0serialization::archive";
    char start[sizeof kBoostSignature - 1] = {};
    if (!in.read(start, sizeof start) || !std::equal(start, start + sizeof start, kBoostSignature))
      throw InputError(path, "", "not an OMPL PlannerData archive (not a Boost binary archive)");
    in.seekg(0);
    const char* part = "header";
    try {
      boost::archive::binary_iarchive ia(in);
      Header h;
      ia >> h;
      checkHeader(path, h, space);
      part = "vertices";
      for (std::size_t i = 0; i < h.vertex_count; ++i) {
        OwnedVertex v;
        ia >> v;
        if (v.state_.size() != space.getSerializationLength())
          throw InputError(path, "vertex " + std::to_string(i), "its state is not an SE(3) state's size");
      }
      part = "edges";
      for (std::size_t i = 0; i < h.edge_count; ++i) {
        OwnedEdge e;
        ia >> e;
        if (e.endpoints_.first >= h.vertex_count || e.endpoints_.second >= h.vertex_count)
          throw InputError(path, "edge " + std::to_string(i), "an end is not a vertex");
      }
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(path, part, std::string("unreadable (") + e.what() + ")");
    }
  }

 private:
  static constexpr std::uint_fast32_t kMarker = 0x5044414D;  // OMPL_PLANNER_DATA_ARCHIVE_MARKER ("PDAM")

  // The archive's records, owning what Boost allocates for them even when a
  // read fails half-way.
  struct OwnedVertex : PlannerDataVertexData {
    OwnedVertex() { v_ = nullptr; }
    ~OwnedVertex() { delete v_; }
  };
  struct OwnedEdge : PlannerDataEdgeData {
    OwnedEdge() { e_ = nullptr; }
    ~OwnedEdge() { delete e_; }
  };

  static void checkHeader(const std::string& path, const Header& h, const ob::StateSpace& space) {
    if (h.marker != kMarker) throw InputError(path, "header", "not an OMPL PlannerData archive (no marker)");
    std::vector<int> signature;
    space.computeSignature(signature);
    if (h.signature != signature)
      throw InputError(path, "header", "state space is not SE(3) (its signature differs from the scenario's space)");
    // A vertex holds at least its serialized state, an edge its two ends and weight.
    const auto size = std::filesystem::file_size(path);
    if (h.vertex_count > size / space.getSerializationLength() || h.edge_count > size / 16)
      throw InputError(path, "header", "claims " + std::to_string(h.vertex_count) + " vertices and " +
                                           std::to_string(h.edge_count) + " edges, more than the file can hold");
  }
};

// `tolerance`: how far from 1 the quaternion's norm may be before it is normalised.
State checkedState(State out, const std::string& path, std::size_t index, double tolerance) {
  const double n = out.q.norm();
  if (!out.t.allFinite() || !std::isfinite(n) || std::fabs(n - 1) > tolerance)
    throw InputError(path, "vertex " + std::to_string(index), "not a finite SE(3) state with a unit quaternion");
  out.q.normalize();
  return out;
}

// Adds each edge once (u < v or v < u, either direction) and counts the
// stored weights that differ from our metric.
void addImportedEdge(ImportedRoadmap& out, const Scenario& s, VertexId u, VertexId v, double stored, double tolerance) {
  if (!out.roadmap.addEdge(u, v)) return;  // the reverse direction, or a self-loop
  const double ours = s.space.distance(out.roadmap.state(u), out.roadmap.state(v));
  out.weights_changed += std::fabs(stored - ours) > tolerance * std::max(1.0, ours);
}

}  // namespace

ImportedRoadmap importPlannerData(const std::string& path, const Scenario& s) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "no such file");
  const auto si = ompl_bridge::omplSpaceFor(s);
  CheckedStorage storage;
  storage.check(path, *si->getStateSpace());
  ob::PlannerData pd(si);
  {
    const CapturedOmplErrors errors;
    storage.load(path.c_str(), pd);
    if (!errors.first().empty()) throw InputError(path, "", "OMPL cannot load it: " + errors.first());
  }
  ImportedRoadmap out;
  out.archive_vertices = pd.numVertices();
  out.archive_edges = pd.numEdges();
  // OMPL keeps SO(3) states normalised to its own rounding.
  for (unsigned i = 0; i < pd.numVertices(); ++i)
    out.roadmap.addVertex(checkedState(ompl_bridge::fromOmpl(pd.getVertex(i).getState()), path, i, 1e-6));
  std::vector<unsigned> targets;
  for (unsigned u = 0; u < pd.numVertices(); ++u) {
    targets.clear();
    pd.getEdges(u, targets);
    for (unsigned v : targets) {
      ob::Cost stored;
      pd.getEdgeWeight(u, v, &stored);
      addImportedEdge(out, s, u, v, stored.value(), 1e-9);
    }
  }
  return out;
}

namespace {

struct GraphMLNode {
  std::string coords;
};
struct GraphMLEdge {
  double weight = 0;
};
using GraphMLGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, GraphMLNode, GraphMLEdge>;

State parseCoords(const std::string& text, const std::string& path, std::size_t index) {
  std::array<double, 7> x{};
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto [next, ec] = std::from_chars(p, end, x[i]);
    if (ec != std::errc{} || (i + 1 < x.size() ? next == end || *next != ',' : next != end))
      throw InputError(path, "node " + std::to_string(index) + ": coords",
                       "expected x,y,z,qx,qy,qz,qw (an SE(3) state), got '" + text.substr(0, 80) + "'");
    p = next + 1;
  }
  State s;
  s.t = {x[0], x[1], x[2]};
  s.q = Eigen::Quaterniond(x[6], x[3], x[4], x[5]);
  // 6 significant digits leave up to ~4e-6 of error per component.
  return checkedState(s, path, index, 1e-4);
}

}  // namespace

ImportedRoadmap importGraphML(const std::string& path, const Scenario& s) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "no such file");
  std::ifstream in(path);
  GraphMLGraph g;
  boost::dynamic_properties dp(boost::ignore_other_properties);
  dp.property("coords", boost::get(&GraphMLNode::coords, g));
  dp.property("weight", boost::get(&GraphMLEdge::weight, g));
  try {
    boost::read_graphml(in, g, dp);
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("not GraphML as OMPL's printGraphML writes it: ") + e.what());
  }
  ImportedRoadmap out;
  out.archive_vertices = boost::num_vertices(g);
  out.archive_edges = boost::num_edges(g);
  for (std::size_t v = 0; v < out.archive_vertices; ++v) out.roadmap.addVertex(parseCoords(g[v].coords, path, v));
  for (const auto e : boost::make_iterator_range(boost::edges(g)))
    addImportedEdge(out, s, static_cast<VertexId>(boost::source(e, g)), static_cast<VertexId>(boost::target(e, g)),
                    g[e].weight, 1e-4);
  return out;
}

namespace {

// The roadmap as OMPL PlannerData, in compacted id order, weights our distances.
void toPlannerData(const Roadmap& g, ob::PlannerData& pd) {
  const Roadmap c = g.compacted();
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

template <typename Write>
void exportWith(const std::string& path, const Roadmap& g, const Scenario& s, Write write) {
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

void exportPlannerData(const std::string& path, const Roadmap& g, const Scenario& s) {
  exportWith(path, g, s, [](const ob::PlannerData& pd, std::ostream& out) { ob::PlannerDataStorage().store(pd, out); });
}

void exportGraphML(const std::string& path, const Roadmap& g, const Scenario& s) {
  exportWith(path, g, s, [](const ob::PlannerData& pd, std::ostream& out) { pd.printGraphML(out); });
}

}  // namespace rsec
