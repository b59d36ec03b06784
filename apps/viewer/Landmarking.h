// Landmark pairs placed by clicking: a point on the reference volume (in a 3D view the first
// opaque hit of the MR along the ray; in a slice or plane view the exact point under the mouse
// on that view's plane) and the same anatomy on the selected modality (its plane, or its
// volume), each pair at the reference frame nearest the current phase. Every edit of the pairs
// (add, delete, move, target, clear) goes through the methods below, which keep the undo
// history (LandmarkHistory). The
// modality's point is kept in the modality's own world (through the inverse of its current
// registration), so that the fit gives referenceFromModality directly. Pairs marked as
// targets are held out of the fit and give the TRE.
#pragma once

#include "viewer/LandmarkHistory.h"

#include "fusion/Landmarks.h"
#include "fusion/Scene.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::app {

struct Landmarking {
    enum class Mode { Off, Reference, Modality };
    Mode mode = Mode::Off;        // what the next click places
    std::size_t modality = 1;     // the modality being registered (volumes first, then planes)
    std::optional<dvec3> pendingReference;
    std::vector<LandmarkPair> pairs;
    bool pooled = true;           // one transform from every phase's pairs
    // The last fit: FRE of the fitted pairs, TRE of the targets (NaN without targets).
    std::optional<fusion::Registration> fitted;
    double freMm = 0.0, treMm = 0.0;
    std::string message;

    LandmarkHistory history;

    // Fits from the pairs; sets `fitted`, FRE, TRE, or `message` when there are too few.
    bool fit();
    // A poor fit is not applied without the user's confirmation (a dialog in the panel, the
    // script's `fit accept-poor`): an FRE over kPoorFreMm, or a TRE over kPoorTreMm where there
    // are targets. The bounds: a landmark fit of a heart to well under a chamber wall's
    // thickness (5 mm FRE: the pairs agree with one rigid motion), and held-out points within a
    // centimetre (10 mm TRE, twice the FRE bound, as a target's error adds its own placement).
    static constexpr double kPoorFreMm = 5.0, kPoorTreMm = 10.0;
    bool poorFit() const { return fitted && (freMm > kPoorFreMm || (!std::isnan(treMm) && treMm > kPoorTreMm)); }
    // "FRE 22.7 mm, TRE 89.9 mm" (0.1 mm; "no targets" without), with ": poor (FRE > 5.0 mm or
    // TRE > 10.0 mm)" for a poor fit.
    std::string fitSummary() const;

    // Edits, each one step of the history. Indices are 0-based; out of range throws
    // std::out_of_range.
    void addPair(const LandmarkPair& pair);
    void erasePair(std::size_t i);
    void movePoint(std::size_t i, bool reference, const dvec3& to);
    void setTarget(std::size_t i, bool target);
    void clearPairs();
    // A change made in place over several frames (a drag in the table): beginEdit() keeps the
    // pairs as they are, endEdit() records the change as one step (nothing when none).
    void beginEdit(std::vector<LandmarkPair> before);
    void endEdit(std::string what);
    bool undo() { return history.undo(pairs); }
    bool redo() { return history.redo(pairs); }

private:
    std::optional<std::vector<LandmarkPair>> editStart_;
};

// Sessions keep the pairs in scene.landmarks (by modality name): the pairs of the first
// modality that has any become the editable ones (and that modality the selected one); saving
// replaces that modality's entries and keeps the others'.
void loadLandmarks(Landmarking& landmarks, const fusion::Scene& scene);
void storeLandmarks(const Landmarking& landmarks, fusion::Scene& scene);
// Makes modality m the one whose pairs are edited: the pairs edited so far go into the scene
// (storeLandmarks), m's pairs come out of it; the history and the fit start afresh (a pending
// reference point stays: it is on the MR, whatever the modality).
void selectLandmarkModality(Landmarking& landmarks, fusion::Scene& scene, std::size_t m);

}  // namespace phasecast::app
