#include "intervote/draw/decision_svg.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/restriction.hpp"
#include "palette.hpp"
#include "plane_shapes.hpp"
#include "plane_view.hpp"
#include "svg.hpp"

namespace intervote::draw {

using namespace detail;

namespace {

constexpr double kMargin = 64;   // room for the axes' labels around the plot
constexpr double kLegend = 230;  // width of the legend column
constexpr double kLine = 15;     // a line of the legend and the caption

std::array<std::size_t, 2> plane_of(const Domain& d, const SvgOptions& o) {
  if (d.size() < 2) throw InputError("plane", "a picture needs a domain of two components or more");
  if (!o.plane) {
    if (d.size() > 2)
      throw InputError("plane", "the domain has " + std::to_string(d.size()) +
                                    " components: name the two to draw (--plane A,B)");
    return {0, 1};
  }
  std::array<std::size_t, 2> out{};
  for (int k = 0; k < 2; ++k) {
    const auto& name = (*o.plane)[k];
    std::size_t c = 0;
    while (c < d.size() && d[c].name != name)
      ++c;
    if (c == d.size()) {
      std::string names;
      for (std::size_t i = 0; i < d.size(); ++i)
        names += (i ? ", " : "") + d[i].name;
      throw InputError("plane", "unknown component '" + name + "' (the domain has " + names + ")");
    }
    out[k] = c;
  }
  if (out[0] == out[1]) throw InputError("plane", "names '" + (*o.plane)[0] + "' twice");
  return out;
}

std::string point_text(const Domain& d, const Point& p) {
  std::string s;
  for (std::size_t c = 0; c < d.size(); ++c)
    s += (c ? ", " : "") + d[c].name + " " + label(p[c]);
  return s;
}

std::string line(double x, double y, const std::string& text, const char* extra = "") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"" + extra + ">" + escape(text) +
         "</text>\n";
}

// Hatching direction per restriction kind, so kinds read apart without colour.
int hatch_angle(std::string_view kind) {
  if (kind == "box") return 45;
  if (kind == "polygon") return 135;
  if (kind == "linear") return 0;
  return 90;
}

std::string marker(const char* cls, const std::array<double, 2>& p, const Point& x,
                   const Domain& d) {
  std::string data;
  for (std::size_t c = 0; c < d.size(); ++c)
    data += " data-" + std::to_string(c) + "=\"" + num(x[c], -1) + "\"";
  const std::string at = " cx=\"" + num(p[0]) + "\" cy=\"" + num(p[1]) + "\"";
  if (std::string_view(cls) == "action")
    return "<circle class=\"action\"" + at + data +
           " r=\"5.5\" fill=\"#000\" stroke=\"#fff\" stroke-width=\"1.5\"/>\n";
  return "<circle class=\"current\"" + at + data +
         " r=\"7\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.8\" stroke-dasharray=\"2 2\"/>\n";
}

}  // namespace

std::string decision_svg(const Scenario& s, const Decision& dec, const SvgOptions& o) {
  const Domain& d = *s.domain;
  const auto [cu, cv] = plane_of(d, o);
  const double r = std::max(80.0, o.size / 2);
  const double top = (o.title.empty() ? 16 : 40) + 24;
  const PlaneView view(d, cu, cv, kMargin + r, top + r, r);
  const std::size_t nb = s.behaviors.size();
  bool projected = false;

  // The agenda's scores as distances from the winner's (0 = the winner's, 1 = the farthest),
  // so the scale reads the same for rules where less wins and where more does.
  std::vector<double> t(dec.agenda.size(), 0);
  double best = 0, spread = 0;
  if (dec.winner && *dec.winner < dec.scores.size()) {
    best = dec.scores[*dec.winner];
    for (double v : dec.scores)
      spread = std::max(spread, std::fabs(v - best));
    for (std::size_t i = 0; i < t.size() && i < dec.scores.size(); ++i)
      t[i] = spread > 0 ? std::fabs(dec.scores[i] - best) / spread : 0;
  }

  std::string defs, restrictions, pieces, proposals, winner;
  // Restrictions: the part of the plane each forbids (the plane minus cl(domain ∩ F)), hatched
  // in its behaviour's colour, through a mask of what it keeps.
  std::map<std::string, int> kinds;  // kinds drawn, for the legend
  const auto whole_domain = std::make_shared<BoxRegion>(s.domain, whole(d));
  for (std::size_t b = 0; b < nb; ++b) {
    const std::string colour = behavior_colour(b);
    for (std::size_t k = 0; k < s.behaviors[b].restrictions.size(); ++k) {
      const RestrictionPtr& rest = s.behaviors[b].restrictions[k];
      const std::string kind(rest->kind());
      const PlaneShape kept = plane_shape(view, d, rest->apply(whole_domain)->shape());
      projected = projected || kept.projected;
      kinds[kind] = hatch_angle(kind);
      const std::string id = std::to_string(b) + "_" + std::to_string(k);
      defs += "<pattern id=\"h" + id +
              "\" patternUnits=\"userSpaceOnUse\" width=\"7\" height=\"7\" "
              "patternTransform=\"rotate(" +
              std::to_string(hatch_angle(kind)) + ")\"><rect width=\"7\" height=\"7\" fill=\"" +
              colour +
              "\" fill-opacity=\"0.10\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"7\" stroke=\"" +
              colour + "\" stroke-width=\"2\" stroke-opacity=\"0.55\"/></pattern>\n";
      defs += "<mask id=\"m" + id +
              "\" maskUnits=\"userSpaceOnUse\" x=\"0\" y=\"0\" width=\"100%\" height=\"100%\">"
              "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/><path fill=\"#000\" "
              "fill-rule=\"evenodd\" d=\"" +
              view.path(kept.rings) + "\"/></mask>\n";
      restrictions += "<path class=\"restriction\" data-behavior=\"" + escape(s.behaviors[b].name) +
                      "\" data-kind=\"" + escape(kind) + "\" d=\"" + view.outline() +
                      "\" fill=\"url(#h" + id + ")\" mask=\"url(#m" + id + ")\"/>\n";
    }
  }
  // The agenda's pieces, filled by score, edged in their proposer's colour, numbered. Edges are
  // stroked outside the piece only (masked by its interior), so the cells a piece is made of
  // show as one set, and a piece of lower dimension (a segment, a point) as a full line.
  std::string edges, ids;
  for (std::size_t i = 0; i < dec.agenda.size(); ++i) {
    const AgendaItem& item = dec.agenda[i];
    const PlaneShape shape = plane_shape(view, d, item.region->shape());
    projected = projected || shape.projected;
    const std::string path = view.path(shape.rings);
    const std::string id = std::to_string(i);
    // A piece of lower dimension in the plane (a discrete value, a median before the vote) has
    // no area to fill: it is drawn as a thick stroke in its score's colour, its proposer's
    // colour at the core, the winner's black around it.
    const Box& h = item.hull;
    const bool thin = h[cu].lo == h[cu].hi || h[cv].lo == h[cv].hi;
    const bool won = dec.winner && *dec.winner == i;
    if (!thin)
      defs += "<mask id=\"p" + id +
              "\" maskUnits=\"userSpaceOnUse\" x=\"0\" y=\"0\" width=\"100%\" height=\"100%\">"
              "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/><path fill=\"#000\" "
              "fill-rule=\"evenodd\" d=\"" +
              path + "\"/></mask>\n";
    const std::string score =
        i < dec.scores.size() ? " data-score=\"" + num(dec.scores[i], -1) + "\"" : "";
    const std::string from = " data-from=\"" + escape(s.behaviors[item.behavior].name) + "\"";
    if (thin && won)
      pieces += "<path class=\"winner\" data-id=\"" + id + "\" d=\"" + path +
                "\" fill=\"none\" stroke=\"#000\" stroke-width=\"12\" stroke-linecap=\"round\" "
                "stroke-linejoin=\"round\"/>\n";
    pieces +=
        "<path class=\"piece\" data-id=\"" + id + "\"" + from + score + " d=\"" + path +
        (thin ? "\" fill=\"none\" stroke=\"" + score_colour(t[i]) +
                    "\" stroke-width=\"8\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n"
              : "\" fill=\"" + score_colour(t[i]) +
                    "\" fill-opacity=\"0.9\" fill-rule=\"evenodd\"/>\n");
    edges += "<path class=\"piece-edge\" data-id=\"" + id + "\" d=\"" + path +
             "\" fill=\"none\" stroke=\"" + behavior_colour(item.behavior) + "\" stroke-width=\"" +
             (thin ? "2.4" : "2.6") + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"" +
             (thin ? "" : " mask=\"url(#p" + id + ")\"") + "/>\n";
    Point mid = midpoint(d, h);
    const auto p = view.at({mid[cu], mid[cv]});
    // Beside a thin piece, on an area's middle.
    ids += "<text class=\"piece-id\" x=\"" + num(thin ? p[0] + 7 : p[0]) + "\" y=\"" +
           num(thin ? p[1] - 6 : p[1] + 4) + "\" text-anchor=\"" + (thin ? "start" : "middle") +
           "\" font-size=\"11\" font-weight=\"bold\" fill=\"#000\" "
           "stroke=\"#fff\" stroke-width=\"2.5\" paint-order=\"stroke\">" +
           id + "</text>\n";
    if (won && !thin)
      winner = "<path class=\"winner\" data-id=\"" + id + "\" d=\"" + path +
               "\" fill=\"none\" stroke=\"#000\" stroke-width=\"5.6\" "
               "stroke-linejoin=\"round\" stroke-linecap=\"round\" mask=\"url(#p" +
               id + ")\"/>\n";
  }
  // Proposals: dashed outlines in the behaviour's colour (indifference spans the component).
  for (std::size_t b = 0; b < nb; ++b)
    for (const Alternative& a : s.behaviors[b].proposals)
      proposals += "<path class=\"proposal\" data-behavior=\"" + escape(s.behaviors[b].name) +
                   "\" d=\"" + view.path(view.rings(a.box)) + "\" fill=\"none\" stroke=\"" +
                   behavior_colour(b) +
                   "\" stroke-width=\"2\" stroke-dasharray=\"6 3\" stroke-linecap=\"round\"/>\n";

  std::string markers;
  if (s.current)
    markers += marker("current", view.at({(*s.current)[cu], (*s.current)[cv]}), *s.current, d);
  if (dec.action)
    markers += marker("action", view.at({(*dec.action)[cu], (*dec.action)[cv]}), *dec.action, d);

  // Legend, beside the plot.
  const double lx = kMargin + 2 * r + kMargin * 0.75;
  double ly = top;
  std::string legend = "<g class=\"legend\" font-size=\"12\" fill=\"#111\">\n";
  legend += line(lx, ly, "Behaviours", " font-weight=\"bold\"");
  for (std::size_t b = 0; b < nb; ++b) {
    ly += kLine;
    legend += "<line x1=\"" + num(lx) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" + num(lx + 22) +
              "\" y2=\"" + num(ly - 4) + "\" stroke=\"" + behavior_colour(b) +
              "\" stroke-width=\"2.5\" stroke-dasharray=\"6 3\"/>\n";
    std::string name = s.behaviors[b].name;
    if (name.size() > 26) name = name.substr(0, 25) + "…";
    legend += "<text class=\"behavior\" x=\"" + num(lx + 28) + "\" y=\"" + num(ly) + "\">" +
              escape(name) + "</text>\n";
  }
  ly += kLine * 1.6;
  legend += line(lx, ly, "Agenda pieces by score", " font-weight=\"bold\"");
  ly += 6;
  defs += "<linearGradient id=\"scores\">";
  for (int k = 0; k <= 4; ++k)
    defs += "<stop offset=\"" + num(k / 4.0) + "\" stop-color=\"" + score_colour(k / 4.0) + "\"/>";
  defs += "</linearGradient>\n";
  legend += "<rect x=\"" + num(lx) + "\" y=\"" + num(ly) +
            "\" width=\"150\" height=\"10\" fill=\"url(#scores)\" stroke=\"#666\" "
            "stroke-width=\"0.5\"/>\n";
  ly += 10 + 12;
  if (dec.winner) {
    legend += line(lx, ly, label(best) + " (winner)", " font-size=\"11\"");
    double far = best;
    for (double v : dec.scores)
      if (std::fabs(v - best) > std::fabs(far - best)) far = v;
    legend += line(lx + 150, ly, label(far), " font-size=\"11\" text-anchor=\"end\"");
  } else {
    legend += line(lx, ly, "none: no winner", " font-size=\"11\"");
  }
  ly += kLine * 1.3;
  legend += "<rect x=\"" + num(lx) + "\" y=\"" + num(ly - 10) +
            "\" width=\"22\" height=\"12\" fill=\"none\" stroke=\"#000\" stroke-width=\"2.8\"/>\n";
  legend += line(lx + 28, ly, "winner");
  ly += kLine;
  legend += "<circle cx=\"" + num(lx + 11) + "\" cy=\"" + num(ly - 4) +
            "\" r=\"5\" fill=\"#000\" stroke=\"#fff\"/>\n" + line(lx + 28, ly, "action chosen");
  ly += kLine;
  legend +=
      "<circle cx=\"" + num(lx + 11) + "\" cy=\"" + num(ly - 4) +
      "\" r=\"6\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.8\" stroke-dasharray=\"2 2\"/>\n" +
      line(lx + 28, ly, "current action");
  for (const auto& [kind, angle] : kinds) {
    ly += kLine;
    defs +=
        "<pattern id=\"legend-" + escape(kind) +
        "\" patternUnits=\"userSpaceOnUse\" width=\"5\" height=\"5\" patternTransform=\"rotate(" +
        std::to_string(angle) +
        ")\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"5\" stroke=\"#444\" "
        "stroke-width=\"1.5\"/></pattern>\n";
    legend += "<rect x=\"" + num(lx) + "\" y=\"" + num(ly - 10) +
              "\" width=\"22\" height=\"12\" fill=\"url(#legend-" + escape(kind) +
              ")\" stroke=\"#888\" stroke-width=\"0.5\"/>\n" +
              line(lx + 28, ly, "forbidden by " + kind);
  }
  legend += "</g>\n";

  // Caption, below: the plane, the other components, what was decided.
  std::vector<std::string> caption;
  caption.push_back(
      view.polar() ? "Polar: " + d[view.polar() && d[cu].circular ? cu : cv].name +
                         " clockwise from up, " + d[d[cu].circular ? cv : cu].name + " outward."
                   : "Cartesian: " + d[cu].name + " rightward, " + d[cv].name + " upward.");
  for (std::size_t c = 0; c < d.size(); ++c) {
    if (c == cu || c == cv) continue;
    std::string text = d[c].name + " in [" + label(d[c].min) + ", " + label(d[c].max) + "]" +
                       (d[c].circular ? " (circular)" : "") + ": action " +
                       (dec.action ? label((*dec.action)[c]) : "none");
    if (s.current) text += ", current " + label((*s.current)[c]);
    if (dec.winner)
      text += ", winner's hull [" + label(dec.agenda[*dec.winner].hull[c].lo) + ", " +
              label(dec.agenda[*dec.winner].hull[c].hi) + "]";
    caption.push_back(text + ".");
  }
  if (projected)
    caption.push_back("Sets that depend on other components are drawn as their projection.");
  if (dec.winner)
    caption.push_back(
        std::to_string(dec.agenda.size()) + " agenda piece" + (dec.agenda.size() == 1 ? "" : "s") +
        "; winner " + std::to_string(*dec.winner) + " (from " +
        s.behaviors[dec.agenda[*dec.winner].behavior].name + ", score " + label(best) + ").");
  else if (!s.options.baseline)
    caption.push_back("Locked: no alternative survived the restrictions" +
                      std::string(dec.fallback ? "; the action is the fallback's." : "."));
  else
    caption.push_back("No vote: the baseline " + std::string(s.options.baseline->name()) +
                      " decided" + (dec.action ? "." : ", and found no action (locked)."));
  if (dec.action) caption.push_back("Action: " + point_text(d, *dec.action) + ".");

  const double plot_bottom = top + 2 * r + (view.polar() ? 24 : 40);
  double cy = std::max(plot_bottom, ly + kLine) + kLine;
  std::string cap = "<g class=\"caption\" font-size=\"12\" fill=\"#222\">\n";
  for (const std::string& c : caption) {
    cap += line(16, cy, c);
    cy += kLine;
  }
  cap += "</g>\n";

  const double width = lx + kLegend;
  const double height = cy + 6;
  std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"intervote-decision\" width=\"" +
      num(width) + "\" height=\"" + num(height) + "\" viewBox=\"0 0 " + num(width) + " " +
      num(height) + "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  svg += "<title>" + escape(o.title.empty() ? "intervote decision" : o.title) + "</title>\n";
  svg += "<defs>\n" + defs + "</defs>\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  if (!o.title.empty()) svg += line(16, 24, o.title, " font-size=\"14\" font-weight=\"bold\"");
  svg += "<g class=\"plot\"" + view.mapping_attributes() + ">\n" + view.axes() +
         "<g class=\"restrictions\">\n" + restrictions + "</g>\n<g class=\"pieces\">\n" + pieces +
         edges + "</g>\n<g class=\"proposals\">\n" + proposals + "</g>\n" + winner + ids + markers +
         "</g>\n";
  svg += legend + cap + "</svg>\n";
  return svg;
}

}  // namespace intervote::draw
