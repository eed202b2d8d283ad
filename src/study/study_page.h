#pragma once
// The study's page, index.html (private to study).
#include <string>
#include <vector>

#include "benthic/study/study.h"

namespace benthic::study_detail {

// One self-contained page: the table (from its Markdown), the published table for reference,
// the histogram of every row (inline SVG), each row's heatmap (`figures`, relative to the
// study's folder; "" for a row without one) and a link to each row's survey report.
std::string StudyPage(const Study& study, const std::vector<StudyRow>& rows,
                      const std::string& table_markdown, const std::vector<std::string>& figures,
                      const std::string& histogram_svg);

}  // namespace benthic::study_detail
