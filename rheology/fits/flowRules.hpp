#pragma once
// The flow-rule table: every law wetgran-fit fits, by the name its FitResult carries
// (FitResult::law), with what the report and the command need of it. Nothing outside
// this table compares law names: a new fit is one file in rheology/fits/ (its fit
// function and its FlowRule row) and one line in flowRules.cpp (docs/architecture.md,
// "How to add a fit").
#include <string>
#include <vector>

#include "rheology/fits/fitResult.hpp"

namespace wetgran::rheology {

struct FlowRule {
  const char* law;          // FitResult::law of the fits it describes
  const char* description;  // one line: the law and where it comes from
  // The fitted curve the report draws over the data (nullptr: none of this kind):
  // eta over the fit's own abscissa (its DataRange "I" or "gammadot"), and |tau| over p.
  double (*viscosity)(const FitResult& fit, double x) = nullptr;
  double (*shearStress)(const FitResult& fit, double p) = nullptr;
  // What the legend adds after the curve's name (its parameters), "" for nothing.
  std::string (*curveLabel)(const FitResult& fit) = nullptr;
  // One warning per fitted value outside the ranges foam_solver's model accepts, or
  // that makes the law ill-posed (a shear stress falling with the strain rate).
  void (*rangeWarnings)(const FitResult& fit, std::vector<std::string>& warnings) = nullptr;
};

// Every row, in the order the laws were added.
const std::vector<FlowRule>& flowRules();

// The row of `fit.law`, or nullptr for a fit of no known law (it gets no curve and no
// range check).
const FlowRule* findFlowRule(const FitResult& fit);

// The warnings of `fit`'s row (none for a fit of no known law): what the command
// prints, the report lists and the dictionary written from the fit carries.
std::vector<std::string> flowRuleWarnings(const FitResult& fit);

// Shared by the rows' hooks: "%.4g", the report's number format, and the check that a
// fitted cohesion c, where the law has one, is not negative.
std::string compactNumber(double value);
std::string noteSuffix(const FitResult& fit);  // " (note)" or ""
bool hasParameter(const FitResult& fit, const char* name);
void cohesionWarning(const FitResult& fit, std::vector<std::string>& warnings);

}  // namespace wetgran::rheology
