// report.md and report.html: the summary table of every metric, then one section per check
// with its tables, figures, notes and the runs (resolution, wall time, command); validation.md,
// the same without the figures and runs.

#include <cctype>
#include <fstream>
#include <sstream>

#include "common/output.hpp"
#include "validation/report.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;

std::string md_cell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  for (char& c : s) c = c == '\n' ? ' ' : c;
  return s;
}

std::string build_line(const Provenance& p) {
  return "commit " + p.git_commit.substr(0, 12) + (p.git_dirty ? " (modified)" : "") + ", " + p.compiler + " " +
         p.build_type + " " + p.flags + ", " + p.cpu + " (" + std::to_string(p.cpus) + " CPUs)";
}

void md_table(std::ostream& os, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  os << "|";
  for (const std::string& h : header) os << " " << md_cell(h) << " |";
  os << "\n|";
  for (size_t i = 0; i < header.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& r : rows) {
    os << "|";
    for (const std::string& c : r) os << " " << md_cell(c) << " |";
    os << "\n";
  }
  os << "\n";
}

namespace {

int failed_count(const std::vector<CheckResult>& results) {
  int n = 0;
  for (const CheckResult& c : results) n += c.failed() ? 1 : 0;
  return n;
}

std::string headline(const ReportInfo& info, const std::vector<CheckResult>& results) {
  const int failed = failed_count(results);
  std::ostringstream os;
  os << (failed ? "FAIL" : "PASS") << ": " << results.size() - failed << " of " << results.size()
     << " checks pass; wall time " << fmt(info.wall_seconds, 4) << " s with " << info.jobs << " job(s)";
  return os.str();
}

void html_table(std::ostream& os, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                const std::string& caption = "", bool link_first = false, const std::string& table_class = "") {
  os << (table_class.empty() ? "<table>" : "<table class=\"" + table_class + "\">");
  if (!caption.empty()) os << "<caption>" << xml_escape(caption) << "</caption>";
  os << "<tr>";
  for (const std::string& h : header) os << "<th>" << xml_escape(h) << "</th>";
  os << "</tr>\n";
  for (const auto& r : rows) {
    os << "<tr>";
    for (size_t i = 0; i < r.size(); ++i) {
      const std::string& c = r[i];
      if (link_first && i == 0) {
        os << "<td><a href=\"#" << xml_escape(c) << "\">" << xml_escape(c) << "</a></td>";
        continue;
      }
      const std::string cls = c == "pass" ? " class=\"pass\"" : (c == "FAIL" || c == "error") ? " class=\"fail\"" : "";
      os << "<td" << cls << ">" << xml_escape(c) << "</td>";
    }
    os << "</tr>\n";
  }
  os << "</table>\n";
}

/// Whether `resolution` begins with `label`, ignoring case ("3D, level 3" and "3d"): then the
/// resolution alone names the run.
bool starts_with_label(const std::string& resolution, const std::string& label) {
  if (label.size() > resolution.size()) return false;
  for (size_t i = 0; i < label.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(resolution[i])) != std::tolower(static_cast<unsigned char>(label[i])))
      return false;
  return true;
}

std::vector<std::vector<std::string>> summary_rows(const std::vector<CheckResult>& results, bool with_reason) {
  std::vector<std::vector<std::string>> rows;
  for (const CheckResult& c : results)
    for (const MetricResult& m : c.metrics) {
      std::string run = m.run;
      for (const RunRecord& rec : c.runs)
        if (rec.label == m.run && !rec.resolution.empty())
          run = starts_with_label(rec.resolution, m.run) ? rec.resolution : m.run + " (" + rec.resolution + ")";
      std::vector<std::string> r{c.name, run, m.name, fmt(m.value, 4), "≤ " + fmt(m.tolerance, 3), m.verdict};
      if (with_reason) r.push_back(m.reason);
      rows.push_back(r);
    }
  return rows;
}

const std::vector<std::string> kSummaryHeader = {"check", "run", "metric", "value", "tolerance", "verdict", "why this tolerance"};

std::vector<std::vector<std::string>> run_rows(const CheckResult& c) {
  std::vector<std::vector<std::string>> rows;
  for (const RunRecord& r : c.runs)
    rows.push_back({r.label, r.resolution, std::to_string(r.exit_code), fmt(r.wall_seconds, 4), fmt(r.cpu_seconds, 4), r.command});
  return rows;
}

const std::vector<std::string> kRunHeader = {"run", "resolution", "exit", "wall time [s]", "CPU time [s]", "command"};

}  // namespace

namespace {

/// The checks as markdown sections: description, error, tables; with_runs adds the figures (as
/// links into figures/), the notes and the runs (resolution, wall time, command).
void md_checks(std::ostream& os, const std::vector<CheckResult>& results, bool with_runs) {
  for (const CheckResult& c : results) {
    os << "## " << c.name << ": " << c.title << " — " << (c.failed() ? "FAIL" : "pass") << "\n\n";
    if (!c.description.empty()) os << c.description << "\n\n";
    if (!c.error.empty()) os << "```\n" << c.error << "\n```\n\n";
    for (const TextTable& t : c.tables) {
      os << "*" << t.caption << "*\n\n";
      md_table(os, t.header, t.rows);
    }
    if (with_runs)
      for (const Figure& f : c.figures) os << "![" << f.caption << "](figures/" << f.file << ")\n\n*" << f.caption << "*\n\n";
    for (const std::string& n : c.notes) os << "- note: " << n << "\n";
    if (!c.notes.empty()) os << "\n";
    if (with_runs) md_table(os, kRunHeader, run_rows(c));
  }
}

}  // namespace

void write_markdown(const fs::path& file, const ReportInfo& info, const std::vector<CheckResult>& results,
                    const std::string& figure_problem) {
  std::ostringstream os;
  os << "# bendcap validation report\n\n**" << headline(info, results) << "**\n\n";
  os << "- version: " << info.provenance.version << "\n- command: `" << info.command << "`\n- started: "
     << info.started_utc << " on " << info.provenance.host << "\n- build: " << build_line(info.provenance) << "\n\n";
  if (!figure_problem.empty()) os << "> " << md_cell(figure_problem) << "\n\n";
  os << "## Summary\n\n";
  md_table(os, kSummaryHeader, summary_rows(results, true));
  md_checks(os, results, true);
  write_file_atomic(file, os.str());
}

void write_docs_page(const fs::path& file, const ReportInfo& info, const std::vector<CheckResult>& results) {
  std::string suites;
  for (const std::string& s : info.selectors) suites += (suites.empty() ? "" : " ") + s;
  const int failed = failed_count(results);
  std::ostringstream os;
  os << "# Validation results\n\n"
     << "Written by the harness (`bendcap-validate`, suites: " << suites << "; commit "
     << info.provenance.git_commit.substr(0, 12) << (info.provenance.git_dirty ? ", modified" : "")
     << "); regenerate it with `scripts/validation_docs.sh " << suites
     << "` rather than editing it. Every metric carries the reason for its tolerance; "
        "[harness.md](harness.md) says how the checks work, and a run's own report.html has the figures.\n\n"
     << "**" << (failed ? "FAIL" : "PASS") << ": " << results.size() - failed << " of " << results.size()
     << " checks pass.**\n\n## Summary\n\n";
  md_table(os, kSummaryHeader, summary_rows(results, true));
  md_checks(os, results, false);
  write_file_atomic(file, os.str());
}

std::string base64_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned b0 = static_cast<unsigned char>(bytes[i]);
    const unsigned b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const unsigned b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const unsigned v = (b0 << 16) | (b1 << 8) | b2;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[v & 63] : '=';
  }
  return out;
}

void write_html(const fs::path& file, const ReportInfo& info, const std::vector<CheckResult>& results,
                const fs::path& figure_dir, const std::string& figure_problem) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>bendcap validation report</title>\n<style>\n"
        "body{font-family:sans-serif;max-width:1150px;margin:1em auto;color:#222}"
        "table{border-collapse:collapse;margin:0.6em 0 1.2em 0;font-size:13px}"
        "caption{text-align:left;font-style:italic;padding:3px 0}"
        "td,th{border:1px solid #bbb;padding:3px 7px;vertical-align:top}th{background:#eee}"
        "td.pass{background:#d9f2d9;font-weight:bold}td.fail{background:#f7c6c6;font-weight:bold}"
        ".verdict-pass{color:#1a7f1a}.verdict-fail{color:#b00000}"
        "pre{background:#f6f6f6;padding:6px;overflow-x:auto}figure{margin:0.5em 0 1.5em 0}"
        "img{max-width:100%;border:1px solid #ddd}figcaption{font-size:13px;font-style:italic}"
        "td:nth-child(4),td:nth-child(5){white-space:nowrap}table.text td:last-child{font-size:12px}"
        "table.cmd td:last-child{font-size:12px;font-family:monospace;word-break:break-all}\n"
        "</style></head><body>\n";
  const bool failed = failed_count(results) > 0;
  os << "<h1>bendcap validation report</h1>\n<p class=\"" << (failed ? "verdict-fail" : "verdict-pass")
     << "\"><b>" << xml_escape(headline(info, results)) << "</b></p>\n";
  os << "<p>version " << xml_escape(info.provenance.version) << " &middot; started " << xml_escape(info.started_utc)
     << " on " << xml_escape(info.provenance.host) << "<br>build: " << xml_escape(build_line(info.provenance))
     << "<br>command: <code>" << xml_escape(info.command) << "</code></p>\n";
  if (!figure_problem.empty()) os << "<pre>" << xml_escape(figure_problem) << "</pre>\n";
  os << "<h2>Summary</h2>\n";
  html_table(os, kSummaryHeader, summary_rows(results, true), "", true, "text");
  for (const CheckResult& c : results) {
    os << "<h2 id=\"" << xml_escape(c.name) << "\">" << xml_escape(c.name) << ": " << xml_escape(c.title)
       << " &mdash; <span class=\"" << (c.failed() ? "verdict-fail\">FAIL" : "verdict-pass\">pass") << "</span></h2>\n";
    if (!c.description.empty()) os << "<p>" << xml_escape(c.description) << "</p>\n";
    if (!c.error.empty()) os << "<pre>" << xml_escape(c.error) << "</pre>\n";
    for (const TextTable& t : c.tables) html_table(os, t.header, t.rows, t.caption);
    for (const Figure& f : c.figures) {
      const std::string b64 = base64_file(figure_dir / f.file);
      os << "<figure>";
      if (!b64.empty()) os << "<img alt=\"" << xml_escape(f.caption) << "\" src=\"data:image/png;base64," << b64 << "\">";
      else os << "<p>(figure " << xml_escape(f.file) << " missing)</p>";
      os << "<figcaption>" << xml_escape(f.caption) << "</figcaption></figure>\n";
    }
    if (!c.notes.empty()) {
      os << "<ul>";
      for (const std::string& n : c.notes) os << "<li>" << xml_escape(n) << "</li>";
      os << "</ul>\n";
    }
    html_table(os, kRunHeader, run_rows(c), "Solver runs (raw outputs under runs/)", false, "cmd");
  }
  os << "</body></html>\n";
  write_file_atomic(file, os.str());
}

}  // namespace bendcap::validation
