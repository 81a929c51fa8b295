"""Plain-SVG scatter panels for the bench table scripts (matplotlib is not a dependency here).

panels_svg(path, panels, limit): one row of panels, each a dict with title, xlabel, points [(x, t)],
crosses [x] (unsolved problems, drawn as red crosses at the time limit) and an optional xstep."""


def panels_svg(path, panels, limit=60.0):
    W, H, L, B, T = 380, 300, 52, 42, 24  # panel size, left, bottom and top margins (px)
    tmax = max([limit] + [t for p in panels for _, t in p["points"]])
    parts = []
    for n, p in enumerate(panels):
        x0 = n * W
        xmax = max([x for x, _ in p["points"]] + list(p.get("crosses", [])) + [1])
        sx = lambda v, x0=x0, xmax=xmax: x0 + L + (W - L - 12) * v / max(xmax, 1)
        sy = lambda t: T + (H - T - B) * (1.0 - t / tmax)
        parts.append(f'<text x="{x0 + W / 2}" y="16" text-anchor="middle" font-size="13">{p["title"]}</text>')
        parts.append(f'<line x1="{x0 + L}" y1="{sy(0)}" x2="{x0 + W - 12}" y2="{sy(0)}" stroke="black"/>')
        parts.append(f'<line x1="{x0 + L}" y1="{sy(0)}" x2="{x0 + L}" y2="{T}" stroke="black"/>')
        for t in range(0, int(tmax) + 1, 10):
            parts.append(f'<text x="{x0 + L - 6}" y="{sy(t) + 4}" text-anchor="end" font-size="11">{t}</text>')
            parts.append(f'<line x1="{x0 + L}" y1="{sy(t)}" x2="{x0 + W - 12}" y2="{sy(t)}" stroke="#ddd"/>')
        step = p.get("xstep") or (1 if xmax <= 10 else 5 if xmax <= 50 else 30 if xmax <= 300 else 90)
        v = 0
        while v <= xmax:
            parts.append(f'<text x="{sx(v)}" y="{sy(0) + 16}" text-anchor="middle" font-size="11">{v:g}</text>')
            v += step
        if p.get("xlabel"):
            parts.append(f'<text x="{x0 + (L + W) / 2}" y="{H - 6}" text-anchor="middle" font-size="11">{p["xlabel"]}</text>')
        parts.append(f'<text x="{x0 + 14}" y="{(T + H - B) / 2}" font-size="11" transform="rotate(-90 {x0 + 14} {(T + H - B) / 2})" text-anchor="middle">time (s)</text>')
        for x, t in p["points"]:
            parts.append(f'<circle cx="{sx(x):.1f}" cy="{sy(t):.1f}" r="3" fill="#1f5fbf" fill-opacity="0.55"/>')
        for x in p.get("crosses", []):
            cx, cy = sx(x), sy(limit)
            parts.append(f'<path d="M{cx - 4},{cy - 4}L{cx + 4},{cy + 4}M{cx - 4},{cy + 4}L{cx + 4},{cy - 4}" stroke="#c0392b" stroke-width="2"/>')
    with open(path, "w") as f:
        f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{len(panels) * W}" height="{H}" font-family="sans-serif">'
                f'<rect width="100%" height="100%" fill="white"/>' + "".join(parts) + "</svg>\n")


def bucket_table(title, buckets, name=str):
    """Prints a markdown table of times per bucket: title | solved | median | max, rows by sorted key."""
    import statistics
    print(f"| {title} | solved | median time (s) | max time (s) |")
    print("|---|---|---|---|")
    for k in sorted(buckets):
        v = buckets[k]
        print(f"| {name(k)} | {len(v)} | {statistics.median(v):.2f} | {max(v):.2f} |")
