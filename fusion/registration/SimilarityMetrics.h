// Similarity of an ultrasound image and the MR resampled at its sample points, for intensity-
// based registration: normalised mutual information (same-contrast pairs), LC² (Wein et al.,
// "Global registration of ultrasound to MRI using the LC2 metric for enabling neurosurgical
// guidance", MICCAI 2013 / "Automatic CT-ultrasound registration...", MedIA 2008) and the MIND-SSC
// self-similarity descriptor distance (Heinrich et al., MICCAI 2013; what DeedsSSC uses). All are
// masked: only samples inside the scan sector AND inside the MR count; all grow with better
// alignment. Plain C++ on sample lists, no geometry: the caller resamples.
#pragma once

#include "fusion/Math.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace phasecast::fusion {

// Samples on a regular grid of dims.x * dims.y * dims.z points (x fastest). `us` is the moving
// ultrasound, `mr` the MR at the same points, `mrGradient` the MR's gradient magnitude there
// (LC² only; may be empty for NMI). A sample counts where mask != 0 and mr is finite (NaN marks
// a point outside the MR volume).
struct MetricSamples {
    ivec3 dims{0, 0, 1};
    std::vector<double> us;
    std::vector<double> mr;
    std::vector<double> mrGradient;
    std::vector<std::uint8_t> mask;

    std::size_t size() const { return std::size_t(dims.x) * dims.y * dims.z; }
    bool counts(std::size_t i) const { return mask[i] != 0 && mr[i] == mr[i]; }
    // Throws std::invalid_argument unless every list has size() entries (mrGradient when needed).
    void validate(bool needGradient) const;
};

// An intensity range mapped onto the histogram's bins; lo >= hi means: the range of the counted
// samples themselves.
struct ValueRange {
    double lo = 0.0, hi = 0.0;
};

struct NmiOptions {
    int bins = 32;  // per image
    ValueRange usRange, mrRange;
};

// Studholme's normalised mutual information (H(US) + H(MR)) / H(US, MR), in [1, 2], with
// entropies in bits. The joint histogram has `bins` x `bins` bins whose centres span each
// range, lo at the centre of the first bin and hi at the centre of the last; every sample is
// spread over the two nearest bin centres of each image with linear weights (a first-order
// B-spline Parzen window), so that the metric changes continuously with the MR values (a plain
// histogram is piecewise constant in the pose and stalls the optimiser). A value on a bin centre
// falls into that bin alone. Returns 1 when fewer than 2 samples count or an image is constant.
double normalizedMutualInformation(const MetricSamples& s, const NmiOptions& options = {});

struct Lc2Options {
    // Half width of the patch, in grid samples: a square on a plane, a cube on a 3D grid (as
    // Wein et al. define it), or with `slicewise` a square within each z slice.
    int patchRadius = 4;
    bool slicewise = false;
    // Patches with fewer counted samples are skipped (a full patch has (2r+1)^2).
    int minPatchSamples = 0;  // 0: half of a full patch
};

// LC²: in the patch around every counted sample (2D or 3D as the grid), the US is fitted by least squares as
// a * MR + b * |grad MR| + c; the patch's LC² is the fraction of the US variance the fit
// explains. The global value is the mean of the patch values weighted by each patch's US
// variance (= sum of explained variances / sum of variances), in [0, 1]. Patches whose US is
// constant carry no weight; when MR and gradient are (nearly) collinear in a patch the fit
// falls back to the one that varies. Returns 0 when no patch counts.
double linearCorrelationOfLinearCombination(const MetricSamples& s, const Lc2Options& options = {});

struct MindOptions {
    int distance = 1;     // neighbour offset of the six- (plane: four-) neighbourhood, in samples
    int patchRadius = 1;  // half width of the box over which squared differences are summed
};

// MIND-SSC (self-similarity context): at every sample, for each of the 12 pairs of non-opposite
// six-neighbourhood offsets (4 on a plane), the patch SSD between the image shifted by the two
// offsets, turned into exp(-D / V) with V the mean of the sample's D's and normalised by the
// largest; descriptors of US and MR are compared by their mean absolute difference. Returns
// 1 - that mean over the counted samples (those of mindCountedSamples; in [0, 1]; 1 when the
// descriptors agree everywhere),
// 0 when no sample counts. Invariant to any locally monotonic or inverting contrast change, and
// to the contrast's scale.
double mindSscSimilarity(const MetricSamples& s, const MindOptions& options = {});
// The same with the ultrasound's descriptors computed once (mindSscDescriptors of s.us over the
// sector mask alone): the registration's moving samples do not change with the pose.
double mindSscSimilarity(const MetricSamples& s, const std::vector<float>& usDescriptors, int channels, const MindOptions& options = {});

// The samples whose descriptors see valid samples only (valid eroded by the descriptor's reach,
// distance + patch radius): the only ones the similarity counts, so that the zeros beyond the
// ultrasound's support or the MR do not enter as an edge.
std::vector<std::uint8_t> mindCountedSamples(const std::vector<std::uint8_t>& valid, ivec3 dims, const MindOptions& options = {});

// The descriptors themselves (channels per sample, channel fastest), of values on the grid
// `dims`; samples with mask 0 are treated as 0. Exposed for tests.
std::vector<float> mindSscDescriptors(const std::vector<double>& values, const std::vector<std::uint8_t>& valid, ivec3 dims,
                                      const MindOptions& options, int* channels);

}  // namespace phasecast::fusion
