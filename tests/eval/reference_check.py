#!/usr/bin/env python3
"""Independent check of `mvp_slam eval` (python3 stdlib only, no shared code with eval/).

Usage: reference_check.py GT.tum EST.tum [KALIBR_IMUCAM.yaml]
With the Kalibr file the estimate is taken as the IMU pose and turned into cam0 (T_w_cam0 = T_w_imu * inv(T_cam0_imu)).
Its stamps are then moved to the camera clock: t_cam = t_imu - timeshift_cam_imu (Kalibr: t_imu = t_cam + shift).
Matching: all (reference, estimate) pairs within 0.05 s, taken closest first, each pose used once; the first 5 s
of the reference are skipped. Also prints how many reference poses have a nearest estimate within 0.05 s.
SLAM alignment: Horn's closed-form quaternion method (largest eigenvector of the 4x4 N matrix, by Jacobi
rotations), a different algorithm from the SVD (Umeyama) used by eval/rigid_alignment.cpp.
"""
import bisect
import math
import sys


def read_tum(path):
    rows = []
    for line in open(path):
        f = line.split()
        if not f or f[0].startswith('#'):
            continue
        rows.append([float(v) for v in f])
    return rows


def quat_to_matrix(qx, qy, qz, qw):
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def matvec(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def read_cam0(path):
    lines = open(path).read().split('\n')
    start = next(i for i, l in enumerate(lines) if l.startswith('cam0:'))
    rows, shift = [], None
    for l in lines[start:]:
        l = l.strip()
        if l.startswith('- [') and len(rows) < 4:
            rows.append([float(v) for v in l[3:-1].split(',')])
        if l.startswith('timeshift_cam_imu:'):
            shift = float(l.split(':')[1])
            break
    return rows, shift


def jacobi_eigen(a):
    n = len(a)
    a = [row[:] for row in a]
    v = [[1.0 if i == j else 0.0 for j in range(n)] for i in range(n)]
    for _ in range(100):
        off = sum(a[i][j] ** 2 for i in range(n) for j in range(n) if i != j)
        if off < 1e-22:
            break
        for p in range(n):
            for q in range(p + 1, n):
                if abs(a[p][q]) < 1e-300:
                    continue
                theta = (a[q][q] - a[p][p]) / (2 * a[p][q])
                t = (1.0 if theta >= 0 else -1.0) / (abs(theta) + math.sqrt(theta * theta + 1))
                c = 1 / math.sqrt(t * t + 1)
                s = t * c
                for k in range(n):
                    akp, akq = a[k][p], a[k][q]
                    a[k][p], a[k][q] = c * akp - s * akq, s * akp + c * akq
                for k in range(n):
                    apk, aqk = a[p][k], a[q][k]
                    a[p][k], a[q][k] = c * apk - s * aqk, s * apk + c * aqk
                for k in range(n):
                    vkp, vkq = v[k][p], v[k][q]
                    v[k][p], v[k][q] = c * vkp - s * vkq, s * vkp + c * vkq
    return [a[i][i] for i in range(n)], v


def horn(src, dst):
    n = len(src)
    ms = [sum(p[i] for p in src) / n for i in range(3)]
    md = [sum(p[i] for p in dst) / n for i in range(3)]
    S = [[0.0] * 3 for _ in range(3)]
    for a, b in zip(src, dst):
        for i in range(3):
            for j in range(3):
                S[i][j] += (a[i] - ms[i]) * (b[j] - md[j])
    (sxx, sxy, sxz), (syx, syy, syz), (szx, szy, szz) = S
    N = [[sxx + syy + szz, syz - szy, szx - sxz, sxy - syx],
         [syz - szy, sxx - syy - szz, sxy + syx, szx + sxz],
         [szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy],
         [sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz]]
    values, vectors = jacobi_eigen(N)
    k = max(range(4), key=lambda i: values[i])
    w, x, y, z = (vectors[r][k] for r in range(4))
    R = quat_to_matrix(x, y, z, w)
    Rm = matvec(R, ms)
    return R, [md[i] - Rm[i] for i in range(3)]


def main():
    gt = read_tum(sys.argv[1])
    est = read_tum(sys.argv[2])
    if len(sys.argv) > 3:
        T, shift = read_cam0(sys.argv[3])
        R_ci = [row[:3] for row in T[:3]]
        t_ci = [T[i][3] for i in range(3)]
        # inv(T_cam_imu): R_ic = R_ci^T, t_ic = -R_ci^T t_ci
        R_ic = [[R_ci[j][i] for j in range(3)] for i in range(3)]
        t_ic = [-v for v in matvec(R_ic, t_ci)]
        converted = []
        for r in est:
            R_wi = quat_to_matrix(*r[4:8])
            p = matvec(R_wi, t_ic)
            converted.append([r[0] - shift, r[1] + p[0], r[2] + p[1], r[3] + p[2]])
        est = converted
    t0 = gt[0][0] + 5.0
    evaluated = [r for r in gt if r[0] >= t0]
    stamps = [r[0] for r in est]
    nearest_within = 0
    candidates = []
    for k, r in enumerate(evaluated):
        i = bisect.bisect_left(stamps, r[0])
        nearest = min((j for j in (i - 1, i) if 0 <= j < len(stamps)), key=lambda j: abs(stamps[j] - r[0]))
        nearest_within += abs(stamps[nearest] - r[0]) <= 0.05
        j = bisect.bisect_left(stamps, r[0] - 0.05)
        while j < len(stamps) and stamps[j] <= r[0] + 0.05:
            candidates.append((abs(stamps[j] - r[0]), k, j))
            j += 1
    candidates.sort()
    used_ref, used_est, matched = set(), set(), {}
    for dt, k, j in candidates:
        if k in used_ref or j in used_est:
            continue
        used_ref.add(k)
        used_est.add(j)
        matched[k] = j
    pairs = [(evaluated[k][1:4], est[matched[k]][1:4]) for k in sorted(matched)]
    print(f'reference poses with a nearest estimate within 0.05 s: {nearest_within}')
    coverage = len(pairs) / len(evaluated)
    R, t = horn([p[1] for p in pairs], [p[0] for p in pairs])
    err3 = []
    err2 = []
    for g, e in pairs:
        a = matvec(R, e)
        err3.append(math.dist([a[i] + t[i] for i in range(3)], g))
        err2.append(math.hypot(e[0] - g[0], e[1] - g[1]))
    rmse = lambda v: math.sqrt(sum(x * x for x in v) / len(v))
    score = lambda v: 0.0 if coverage < 0.99 else sum(min(100, 100 * math.exp(-0.46052 * x)) for x in v) / len(v)
    print(f'evaluated {len(evaluated)} matched {len(pairs)} coverage {coverage:.6f}')
    print(f'ape_3d_rmse {rmse(err3):.6f} score_slam {score(err3):.4f}')
    print(f'ape_2d_rmse {rmse(err2):.6f} score_localization {score(err2):.4f}')


main()
