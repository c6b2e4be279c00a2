"""Stack depth from GCC's -fcallgraph-info=su call graphs (one .ci file, VCG text, per object),
and the component's step() functions in them."""

import re

NODE = re.compile(r'node: \{ title: "((?:[^"\\]|\\.)*)" label: "((?:[^"\\]|\\.)*)"')
EDGE = re.compile(r'edge: \{ sourcename: "((?:[^"\\]|\\.)*)" targetname: "((?:[^"\\]|\\.)*)"')
USAGE = re.compile(r"(\d+) bytes \(([a-z,]+)\)$")

# The component's step() by its demangled name: the class today, the class template
# acs::Component<Vehicle> (one instance per vehicle) once it is one. Clones (.part, .isra,
# .constprop) are callees of step(), not step() itself.
STEP = re.compile(r"^acs::(?:AttitudeControlComponent|Component<.+>)::step\(")


class Fn:
    """One call-graph node: the label's first line is the function's pretty name, its last
    "N bytes (qualifier)" when GCC compiled the function (None: external)."""

    def __init__(self, title, label):
        self.title = title
        lines = label.split("\\n")
        self.pretty = lines[0]
        self.stack = None
        self.qualifier = None
        m = USAGE.search(lines[-1])
        if m:
            self.stack = int(m.group(1))
            self.qualifier = m.group(2)
        self.callees = []


def load_callgraph(ci_texts):
    """Every node of the graphs, by title; a function defined in one file and called from
    another keeps the node that has its stack figure."""
    nodes = {}
    edges = []
    for text in ci_texts:
        for title, label in NODE.findall(text):
            fn = Fn(title, label)
            old = nodes.get(title)
            if old is None or (old.stack is None and fn.stack is not None):
                nodes[title] = fn
        edges += EDGE.findall(text)
    for src, dst in edges:
        if src in nodes and dst in nodes and dst not in nodes[src].callees:
            nodes[src].callees.append(dst)
    return nodes


def symbol_of(title):
    """The linker symbol of a call-graph node ("file:sym" for local functions)."""
    return title.rsplit(":", 1)[-1] if ":" in title else title


def object_of(title):
    """The object file ("component.cpp.obj") a "file:sym" node was compiled into, else None."""
    return title.rsplit(":", 1)[0].rsplit("/", 1)[-1] + ".obj" if ":" in title else None


def step_functions(symbols, demangled):
    """[(symbol, demangled name)] of the step() functions among SYMBOLS (DEMANGLED: their
    demangled names, in the same order), sorted by name, each once."""
    found = {sym: name for sym, name in zip(symbols, demangled)
             if STEP.match(name) and "[clone" not in name}
    return sorted(found.items(), key=lambda item: item[1])


def compiled_node(nodes, symbol):
    """The title of the node GCC compiled SYMBOL in, or None. A template instance is emitted
    as "file:symbol" in each file that instantiates it: any one of them will do."""
    titles = sorted(t for t, fn in nodes.items() if symbol_of(t) == symbol and fn.stack is not None)
    return titles[0] if titles else None


def deepest(nodes, root, leaf_cost):
    """(depth, path, problems): the deepest path from ROOT, summing GCC's frames; an external
    leaf costs leaf_cost(symbol) = (bytes, detail). Path entries: (pretty, bytes, how)."""
    memo = {}
    problems = set()

    def visit(title, active):
        if title in memo:
            return memo[title]
        fn = nodes[title]
        if title in active:
            problems.add(f"recursion through {fn.pretty}")
            return 0, []
        if fn.stack is None:
            cost, detail = leaf_cost(symbol_of(title))
            memo[title] = (cost, [(fn.pretty, cost, detail)])
            return memo[title]
        if fn.qualifier != "static":
            problems.add(f"{fn.pretty}: stack usage is {fn.qualifier}")
        best, best_path = 0, []
        for callee in fn.callees:
            depth, path = visit(callee, active | {title})
            if depth > best:
                best, best_path = depth, path
        memo[title] = (fn.stack + best, [(fn.pretty, fn.stack, "gcc")] + best_path)
        return memo[title]

    depth, path = visit(root, frozenset())
    return depth, path, problems


def reachable(nodes, root):
    seen, todo = set(), [root]
    while todo:
        title = todo.pop()
        if title not in seen:
            seen.add(title)
            todo += nodes[title].callees
    return seen


def externals_of(nodes, root):
    """Symbols reachable from ROOT that GCC did not compile here (precompiled: the C library)."""
    return sorted({symbol_of(t) for t in reachable(nodes, root) if nodes[t].stack is None})


def callers_of(nodes, root, symbols):
    """Pretty names of the functions under ROOT that call one of SYMBOLS."""
    return sorted({nodes[t].pretty for t in reachable(nodes, root)
                   for c in nodes[t].callees if symbol_of(c) in symbols})


def tree_code_bytes(nodes, root, code_symbols):
    """(bytes, missing): code of the functions GCC compiled in ROOT's call tree, from
    CODE_SYMBOLS {(object, symbol) or (None, symbol): size}; MISSING: titles not found."""
    total, missing = 0, []
    for title in sorted(reachable(nodes, root)):
        if nodes[title].stack is None:
            continue
        sym = symbol_of(title)
        size = code_symbols.get((object_of(title), sym), code_symbols.get((None, sym)))
        if size is None:
            missing.append(title)
        else:
            total += size
    return total, missing
