/* vmath.h - small, allocation-free 3-D math: vectors, rotations, rigid
 * transforms, Yaskawa Rx,Ry,Rz angles and quaternions.
 *
 * Conventions (doc/conventions.md#yaskawa-angles):
 *  - lengths in mm, angles in radians unless the name ends in _deg;
 *  - Yaskawa angles: R = Rz(rz) * Ry(ry) * Rx(rx) (fixed X, then Y, then Z),
 *    degrees in (-180, 180]; at |ry| = 90 rx is set to 0;
 *  - a pose6 is [x, y, z, rx, ry, rz] in mm and Yaskawa degrees.
 */
#ifndef CADOLP_VMATH_H
#define CADOLP_VMATH_H

typedef struct { double x, y, z; } vec3_t;
typedef struct { double m[3][3]; } mat3_t;          /* row-major m[row][col] */
typedef struct { mat3_t r; vec3_t p; } xform_t;     /* x' = r * x + p */
typedef struct { double w, x, y, z; } quat_t;       /* unit quaternion */

#define VM_PI 3.14159265358979323846
#define VM_DEG (VM_PI / 180.0)

vec3_t vm_v3(double x, double y, double z);
vec3_t vm_add(vec3_t a, vec3_t b);
vec3_t vm_sub(vec3_t a, vec3_t b);
vec3_t vm_scale(vec3_t a, double s);
double vm_dot(vec3_t a, vec3_t b);
vec3_t vm_cross(vec3_t a, vec3_t b);
double vm_norm(vec3_t a);

mat3_t vm_mat3_identity(void);
mat3_t vm_mat3_mul(const mat3_t *a, const mat3_t *b);
mat3_t vm_mat3_transpose(const mat3_t *a);
vec3_t vm_mat3_apply(const mat3_t *a, vec3_t v);
mat3_t vm_rotx(double a);
mat3_t vm_roty(double a);
mat3_t vm_rotz(double a);
/* Angle (rad, 0..pi) of the rotation a^T * b: the distance of two rotations. */
double vm_mat3_angle(const mat3_t *a, const mat3_t *b);
/* 0 when r is orthonormal and right-handed within tol; 1 not orthonormal
 * (or a scaled matrix); 2 orthonormal but mirrored (det < 0). */
int vm_mat3_check(const mat3_t *r, double tol);

xform_t vm_xf_identity(void);
xform_t vm_xf_mul(const xform_t *a, const xform_t *b);   /* a * b */
xform_t vm_xf_inv(const xform_t *a);
vec3_t vm_xf_apply(const xform_t *a, vec3_t v);

/* Yaskawa angles (degrees) <-> rotation matrix. */
mat3_t vm_rot_from_rpy_deg(double rx, double ry, double rz);
void vm_rpy_deg_from_rot(const mat3_t *r, double out[3]);
xform_t vm_xf_from_pose(const double p[6]);
void vm_pose_from_xf(const xform_t *x, double p[6]);

quat_t vm_quat_from_mat3(const mat3_t *r);
mat3_t vm_mat3_from_quat(quat_t q);
/* Shortest-path spherical interpolation, t in [0, 1]. */
quat_t vm_quat_slerp(quat_t a, quat_t b, double t);

/* Wrap to (-180, 180] degrees / (-pi, pi] radians. */
double vm_wrap_deg(double a);
double vm_wrap_rad(double a);

#endif
