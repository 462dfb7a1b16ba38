#!/usr/bin/env python3
"""Every relative link and picture of the README and of the documents it points to resolves.

usage: check_links.py REPO_ROOT
Checks README.md, CONVENTIONS.md, examples/**/*.md and data/*.md: each [text](target) or
![alt](target) that is not a URL or a bare #anchor must name a file or folder that exists
(relative to the document); a #anchor into a Markdown file must match one of its headings.
"""
import glob
import os
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def anchors(path):
    out = set()
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            if line.startswith("#"):
                title = line.lstrip("#").strip().lower()
                slug = re.sub(r"[^\w\- ]", "", title).replace(" ", "-")
                out.add(slug)
    return out


def main():
    root = sys.argv[1]
    docs = [os.path.join(root, "README.md"), os.path.join(root, "CONVENTIONS.md")]
    docs += glob.glob(os.path.join(root, "examples", "**", "*.md"), recursive=True)
    docs += glob.glob(os.path.join(root, "data", "*.md"))
    bad = []
    for doc in docs:
        with open(doc, encoding="utf-8") as fh:
            text = fh.read()
        # code spans and fenced blocks are not links
        text = re.sub(r"```.*?```", "", text, flags=re.S)
        text = re.sub(r"`[^`\n]*`", "", text)
        for target in LINK.findall(text):
            if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                continue
            path, _, anchor = target.partition("#")
            full = os.path.normpath(os.path.join(os.path.dirname(doc), path))
            if not os.path.exists(full):
                bad.append(f"{os.path.relpath(doc, root)}: '{target}' does not exist")
            elif anchor and full.endswith(".md") and anchor not in anchors(full):
                bad.append(f"{os.path.relpath(doc, root)}: '{target}' names no heading of that file")
    for line in bad:
        print(line)
    print(f"check_links: {len(docs)} documents, {len(bad)} broken links")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
