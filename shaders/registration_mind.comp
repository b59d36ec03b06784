// The MIND-SSC registration metric (fusion/registration/SimilarityMetrics.h) on the GPU, one
// invocation per sample of the moving grid (x fastest), in the stages render/RegistrationMetricPass
// dispatches in order; each stage that sums leaves one partial sum per work group, which the
// REDUCE stage adds up in double into a result slot. The CPU path (FixedVolume::resample,
// mindSscSimilarity) is the reference, step for step:
//   RESAMPLE  the MR at each masked sample's point for the candidate pose, with the reslice
//             pass's sampler (shaders/reslice.comp: hardware trilinear on the texture, clamp to
//             edge, outside beyond the outer half voxel); I = value where counted, else 0.
//   DISTANCE  for each of the descriptor's channels (pairs of neighbour offsets a, b), the box
//             mean of (I(y + a - b) - I(y))^2 over the box about x + b, each clipped to the grid;
//             partial sums of the channels' mean (the descriptor's global mean V).
//   COMPARE   where the counted samples' erosion by the descriptor's reach holds: the descriptor
//             exp(-D / V(x)) normalised by its largest channel, against the ultrasound's; partial
//             sums (sum of mean absolute differences, counted, masked, masked inside the MR).
//   REDUCE    one work group: the partial sums into slot uSlot of the result buffer.
#define RESAMPLE 1
#define DISTANCE 2
#define COMPARE 3
#define REDUCE 4
#ifndef STAGE
#define STAGE RESAMPLE
#endif
#define GROUP 256
#define MAX_CHANNELS 12

layout(local_size_x = GROUP) in;

layout(std430, binding = 0) readonly buffer Mask { uint mask[]; };        // the grid's mask, one per sample
layout(std430, binding = 1) buffer Image { float image[]; };              // I: the resliced MR, 0 where not counted
layout(std430, binding = 2) buffer Valid { uint valid[]; };               // 1 where counted (mask and inside the MR)
layout(std430, binding = 3) buffer Distances { float distances[]; };      // D, channels per sample
layout(std430, binding = 4) readonly buffer UsDescriptors { float us[]; };  // channels per sample
layout(std430, binding = 5) buffer Partials { vec4 partials[]; };         // one per work group
layout(std430, binding = 6) buffer Result { dvec4 result[]; };            // slot 0: V's sum, slot 1: the comparison's

uniform ivec3 uDims;  // the grid's samples per axis
uniform int uChannels;
uniform ivec3 uOffsetA[MAX_CHANNELS];  // the channel's neighbour offsets a and b
uniform ivec3 uOffsetB[MAX_CHANNELS];
uniform ivec3 uBoxRadius;    // the patch's half widths (0 across a plane)
uniform ivec3 uReach;        // the descriptor's reach, distance + patch radius (0 across a plane)
uniform mat4 uTextureFromGrid;  // grid sample -> MR texture coordinates, for the candidate pose
uniform int uSlot;
uniform int uPartialCount;
layout(binding = 0) uniform sampler3D uMr;

shared vec4 groupSums[GROUP];

int sampleCount() { return uDims.x * uDims.y * uDims.z; }
ivec3 gridPoint(int i) { return ivec3(i % uDims.x, (i / uDims.x) % uDims.y, i / (uDims.x * uDims.y)); }
int indexOf(ivec3 p) { return (p.z * uDims.y + p.y) * uDims.x + p.x; }
ivec3 clampToGrid(ivec3 p) { return clamp(p, ivec3(0), uDims - 1); }

// The work group's sum of each invocation's `v`, written by its first invocation as its partial.
void writeGroupSum(vec4 v) {
    groupSums[gl_LocalInvocationID.x] = v;
    barrier();
    for (uint s = GROUP / 2; s > 0; s >>= 1) {
        if (gl_LocalInvocationID.x < s) groupSums[gl_LocalInvocationID.x] += groupSums[gl_LocalInvocationID.x + s];
        barrier();
    }
    if (gl_LocalInvocationID.x == 0) partials[gl_WorkGroupID.x] = groupSums[0];
}

#if STAGE == RESAMPLE
void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= sampleCount()) return;
    float value = 0.0;
    uint counted = 0u;
    if (mask[i] != 0u) {
        vec3 tc = (uTextureFromGrid * vec4(vec3(gridPoint(i)), 1.0)).xyz;
        if (all(greaterThanEqual(tc, vec3(0.0))) && all(lessThanEqual(tc, vec3(1.0)))) {
            value = texture(uMr, tc).r;
            counted = 1u;
        }
    }
    image[i] = value;
    valid[i] = counted;
}
#elif STAGE == DISTANCE
// The mean over the clipped box about q of (I(y + delta) - I(y))^2, y + delta clamped.
float boxMeanSquare(ivec3 q, ivec3 delta) {
    ivec3 lo = max(q - uBoxRadius, ivec3(0)), hi = min(q + uBoxRadius, uDims - 1);
    float sum = 0.0;
    for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
            for (int x = lo.x; x <= hi.x; ++x) {
                ivec3 p = ivec3(x, y, z);
                float e = image[indexOf(clampToGrid(p + delta))] - image[indexOf(p)];
                sum += e * e;
            }
    ivec3 n = hi - lo + 1;
    return sum / float(n.x * n.y * n.z);
}

void main() {
    int i = int(gl_GlobalInvocationID.x);
    float mean = 0.0;
    if (i < sampleCount()) {
        ivec3 p = gridPoint(i);
        for (int k = 0; k < uChannels; ++k) {
            float d = boxMeanSquare(clampToGrid(p + uOffsetB[k]), uOffsetA[k] - uOffsetB[k]);
            distances[i * uChannels + k] = d;
            mean += d;
        }
        mean /= float(uChannels);
    }
    writeGroupSum(vec4(mean, 0.0, 0.0, 0.0));
}
#elif STAGE == COMPARE
// The counted samples eroded by the reach, the grid's faces not counting as outside.
bool seesCountedOnly(ivec3 p) {
    ivec3 lo = max(p - uReach, ivec3(0)), hi = min(p + uReach, uDims - 1);
    for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
            for (int x = lo.x; x <= hi.x; ++x)
                if (valid[indexOf(ivec3(x, y, z))] == 0u) return false;
    return true;
}

void main() {
    int i = int(gl_GlobalInvocationID.x);
    vec4 sums = vec4(0.0);
    if (i < sampleCount()) {
        sums.z = mask[i] != 0u ? 1.0 : 0.0;
        sums.w = valid[i] != 0u ? 1.0 : 0.0;
        if (valid[i] != 0u && seesCountedOnly(gridPoint(i))) {
            float meanV = max(float(result[0].x / double(sampleCount())), 1e-12);
            float v = 0.0;
            for (int k = 0; k < uChannels; ++k) v += distances[i * uChannels + k];
            v = clamp(v / float(uChannels), 1e-3 * meanV, 1e3 * meanV);
            float f[MAX_CHANNELS];
            float largest = 0.0;
            for (int k = 0; k < uChannels; ++k) {
                f[k] = exp(-distances[i * uChannels + k] / v);
                largest = max(largest, f[k]);
            }
            float d = 0.0;
            for (int k = 0; k < uChannels; ++k) d += abs(us[i * uChannels + k] - f[k] / largest);
            sums.x = d / float(uChannels);
            sums.y = 1.0;
        }
    }
    writeGroupSum(sums);
}
#elif STAGE == REDUCE
shared dvec4 doubleSums[GROUP];

void main() {
    dvec4 sum = dvec4(0.0);
    for (int k = int(gl_LocalInvocationID.x); k < uPartialCount; k += GROUP) sum += dvec4(partials[k]);
    doubleSums[gl_LocalInvocationID.x] = sum;
    barrier();
    for (uint s = GROUP / 2; s > 0; s >>= 1) {
        if (gl_LocalInvocationID.x < s) doubleSums[gl_LocalInvocationID.x] += doubleSums[gl_LocalInvocationID.x + s];
        barrier();
    }
    if (gl_LocalInvocationID.x == 0) result[uSlot] = doubleSums[0];
}
#endif
