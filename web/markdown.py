#!/usr/bin/env python3
"""docs/COURSE.md as a page of the published folder (course.html), with an anchor per step.

The suite's own small converter, enough for the project's documents: headings, paragraphs,
lists, fenced code, tables, `code`, **bold**, *emphasis* and [links](...). A heading
"## Step N ..." gets the anchor step-N, which the index page links to; links to other files
of docs/ become links to the repository's text, kept as written.

Usage: markdown.py INPUT.md OUTPUT.html
"""
import html
import re
import sys


def inline(text):
    out = html.escape(text, quote=False)
    out = re.sub(r"`([^`]+)`", r"<code>\1</code>", out)
    out = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", out)
    out = re.sub(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])", r"<em>\1</em>", out)
    out = re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", r'<a href="\2">\1</a>', out)
    return out


def anchor(title, used):
    step = re.match(r"Step (\d+)\b", title)
    base = "step-" + step.group(1) if step else re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-")
    name, k = base, 2
    while name in used:
        name, k = f"{base}-{k}", k + 1
    used.add(name)
    return name


def convert(lines):
    out, used = [], set()
    paragraph, items, in_code, table = [], None, False, []

    def flush():
        nonlocal paragraph, items, table
        if paragraph:
            out.append("<p>" + inline(" ".join(paragraph)) + "</p>")
            paragraph = []
        if items is not None:
            tag, entries = items
            out.append(f"<{tag}>" + "".join(f"<li>{inline(e)}</li>" for e in entries) + f"</{tag}>")
            items = None
        if table:
            rows = [r for r in table if not re.match(r"^\|?\s*:?-+", r.strip().strip("|").strip() or "-")]
            cells = [[c.strip() for c in r.strip().strip("|").split("|")] for r in rows]
            head, body = cells[0], cells[1:]
            out.append("<table><thead><tr>" + "".join(f"<th>{inline(c)}</th>" for c in head) +
                       "</tr></thead><tbody>" +
                       "".join("<tr>" + "".join(f"<td>{inline(c)}</td>" for c in r) + "</tr>"
                               for r in body) + "</tbody></table>")
            table = []

    for line in lines:
        if line.startswith("```"):
            flush()
            out.append("</code></pre>" if in_code else "<pre><code>")
            in_code = not in_code
            continue
        if in_code:
            out.append(html.escape(line))
            continue
        heading = re.match(r"^(#{1,4})\s+(.*)$", line)
        if heading:
            flush()
            level, title = len(heading.group(1)), heading.group(2).strip()
            out.append(f'<h{level} id="{anchor(title, used)}">{inline(title)}</h{level}>')
            continue
        if line.strip().startswith("|"):
            if paragraph or items is not None:
                flush()
            table.append(line)
            continue
        if table:
            flush()
        bullet = re.match(r"^\s*(?:[-*]|(\d+)\.)\s+(.*)$", line)
        if bullet:
            if paragraph:
                flush()
            tag = "ol" if bullet.group(1) else "ul"
            if items is None or items[0] != tag:
                flush()
                items = (tag, [])
            items[1].append(bullet.group(2))
            continue
        if not line.strip():
            flush()
            continue
        if items is not None and line.startswith(" "):
            items[1][-1] += " " + line.strip()  # a list item's next line
            continue
        paragraph.append(line.strip())
    flush()
    return "\n".join(out)


def main():
    source, target = sys.argv[1], sys.argv[2]
    with open(source, encoding="utf-8") as f:
        lines = f.read().splitlines()
    title = lines[0].lstrip("# ").strip() if lines else "Course"
    page = ("<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            f"<title>{html.escape(title)}</title>\n<link rel=\"stylesheet\" href=\"page.css\">\n<link rel=\"icon\" href=\"data:,\">\n"
            "</head>\n<body class=\"text\">\n<p><a href=\"index.html\">← la table du cours · "
            "the course's table</a></p>\n" + convert(lines) + "\n</body>\n</html>\n")
    with open(target, "w", encoding="utf-8") as f:
        f.write(page)


if __name__ == "__main__":
    main()
