// Texture units and limits shared by C++ (render/Bindings.h includes this file) and GLSL.
// Only #defines here: the file is valid in both languages.
#ifndef PHASECAST_BINDINGS_GLSL
#define PHASECAST_BINDINGS_GLSL

#define PC_MAX_VOLUMES 4      /* volume modalities in one ray march */
#define PC_MAX_PLANES 8       /* ultrasound planes in one ray march */
#define PC_MAX_CLIP_PLANES 4  /* the scene's, and each layer's own */
#define PC_TF_SIZE 256        /* entries of every transfer-function row */
#define PC_MAX_VIEW_LINES 16  /* lines a slice view draws on top: crosshair, plane intersections */
#define PC_SURFACE_GRADIENT 0.1  /* gradient shading: transfer units per mm of a fully lit surface */

#define PC_UNIT_VOLUME_A 0    /* PC_MAX_VOLUMES units: frame at or before the phase */
#define PC_UNIT_VOLUME_B 4    /* PC_MAX_VOLUMES units: frame after (temporal blending) */
#define PC_UNIT_TRANSFER 8    /* one 2D texture, row i = transfer function of volume i */
#define PC_UNIT_PLANE_A 9     /* PC_MAX_PLANES units */
#define PC_UNIT_PLANE_B 17    /* PC_MAX_PLANES units */

#define PC_UNIT_OCCUPANCY 25  /* PC_MAX_VOLUMES units: brick occupancy, frames stacked in z */

/* Samplers are bound to the units above, or, with BINDLESS (where the driver has
   GL_ARB_bindless_texture: render/TextureAccess.h), set as 64-bit texture handles, with no
   unit limit. GLSL only: the first include of this file comes before any declaration. */
#if defined(BINDLESS) && !defined(__cplusplus)
#extension GL_ARB_bindless_texture : require
#define PC_SAMPLER(unit) layout(bindless_sampler)
#else
#define PC_SAMPLER(unit) layout(binding = unit)
#endif

#define PC_IMAGE_OUTPUT 0     /* image unit: the RGBA8 picture a compute pass writes */
#define PC_BUFFER_COUNTERS 0  /* shader storage: work counters (samples taken), COUNT_SAMPLES */
#define PC_UNIFORM_MARCH 0    /* uniform buffer: the march's parameters (march_params.glsl) */
#ifndef PC_TILE_X
#define PC_TILE_X 8           /* compute work-group size of the per-pixel passes (the march's may */
#define PC_TILE_Y 8           /* be set: RayCaster::setTile, bench --tiles) */
#endif

#endif
