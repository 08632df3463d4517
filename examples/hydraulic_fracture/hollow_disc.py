#!/usr/bin/env python3
"""Mean stress of an elastic hollow disc over an annulus, to compare with in.hydrofrac's annulus.

A disc of radius R with a traction-free hole of radius a, loaded on its rim by the far-field
stress (sxx, syy) (plane elasticity, isotropic): the isotropic part is Lame's solution
sigma_rr = A + B / r^2, the deviatoric part Michell's cos 2 theta solution of the Airy function
phi = (A r^2 + B r^4 + C r^-2 + D) cos 2 theta (Timoshenko & Goodier 1970, sec. 43). Prints the
area means of sigma_xx and sigma_yy over r0 < r < r1 (Kirsch's infinite plate: the far field).

  python3 hollow_disc.py A_OVER_R R0_OVER_R R1_OVER_R [SXX SYY]   (default -200 -100)
"""
import sys

import numpy as np


def hollow_disc(a, sxx, syy):
    """sigma_xx(r, theta), sigma_yy(r, theta) of the disc of radius 1 with a hole of radius a."""
    p, s = (sxx + syy) / 2, (sxx - syy) / 2
    a0, b0 = np.linalg.solve([[1, a**-2], [1, 1]], [0, p])  # sigma_rr(a) = 0, sigma_rr(1) = p

    def rows(r):  # sigma_rr / cos 2theta and sigma_rtheta / sin 2theta in A, B, C, D
        return [[-2, 0, -6 / r**4, -4 / r**2], [2, 6 * r**2, -6 / r**4, -2 / r**2]]

    A, B, C, D = np.linalg.solve(rows(a) + rows(1.0), [0, 0, s, -s])

    def stress(r, t):
        srr = a0 + b0 / r**2 - (2 * A + 6 * C / r**4 + 4 * D / r**2) * np.cos(2 * t)
        stt = a0 - b0 / r**2 + (2 * A + 12 * B * r**2 + 6 * C / r**4) * np.cos(2 * t)
        srt = (2 * A + 6 * B * r**2 - 6 * C / r**4 - 2 * D / r**2) * np.sin(2 * t)
        c, n = np.cos(t), np.sin(t)
        return (srr * c * c + stt * n * n - 2 * srt * n * c,
                srr * n * n + stt * c * c + 2 * srt * n * c)

    return stress


def main():
    a, r0, r1 = (float(v) for v in sys.argv[1:4])
    sxx, syy = (float(v) for v in sys.argv[4:6]) if len(sys.argv) > 5 else (-200.0, -100.0)
    r, t = np.meshgrid(np.linspace(r0, r1, 2001), np.linspace(0, 2 * np.pi, 721)[:-1])
    sx, sy = hollow_disc(a, sxx, syy)(r, t)
    print(f"annulus mean sigma_xx {(sx * r).sum() / r.sum():.1f} sigma_yy {(sy * r).sum() / r.sum():.1f}")


if __name__ == "__main__":
    main()
