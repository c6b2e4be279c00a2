"""Stack depth and code of step() call trees from canned -fcallgraph-info=su graphs."""

from conftest import fixture_text
from target_report import callgraph, sizes

PREFIX = "/src/fsw/src/component.cpp:"
S_IDEAL = "_ZN3acs9ComponentINS_12IdealVehicleEE4stepEPKNS_7StateInEPKNS_8TargetInE"
S_CSM = "_ZN3acs9ComponentINS_10CsmVehicleEE4stepEPKNS_9ImuSampleEPKNS_8TargetInE"
A_CSM = "_ZN3acs9ComponentINS_10CsmVehicleEE7actuateENS_5InputE"
UPDATE = ("_ZNK3acs18AttitudeController6updateERKN5Eigen10QuaternionIdLi0EEERKNS1_6MatrixIdLi3E"
          "Li1ELi0ELi3ELi1EEERKNS_9ReferenceE")


def graph():
    return callgraph.load_callgraph([fixture_text("component.cpp.ci"),
                                     fixture_text("controller.cpp.ci")])


def test_step_functions_by_demangled_name():
    names = {
        "a": "acs::AttitudeControlComponent::step(acs::StateIn const*, acs::TargetIn const*)",
        "b": "acs::Component<acs::IdealVehicle>::step(acs::StateIn const*, acs::TargetIn const*)",
        "c": "acs::Component<acs::CsmVehicle>::step(acs::ImuSample const*, acs::TargetIn const*)",
        # not step() of the component:
        "d": "acs::AttitudeControlComponent::step(acs::StateIn const*, acs::TargetIn const*)"
             " [clone .part.0]",
        "e": "acs::Component<acs::IdealVehicle>::reset()",
        "f": "acs::Executive<acs::Component<acs::IdealVehicle> >::step()",
        "g": "acs::sim::Component<acs::IdealVehicle>::step(double)",
        "h": "acs::Component<acs::IdealVehicle>::stepCount() const",
        "i": "step",
    }
    found = callgraph.step_functions(list(names), list(names.values()))
    assert found == sorted([(k, names[k]) for k in "abc"], key=lambda kv: kv[1])


def test_a_node_keeps_the_stack_figure_of_the_file_that_compiled_it():
    texts = [fixture_text("component.cpp.ci"), fixture_text("controller.cpp.ci")]
    for order in (texts, texts[::-1]):
        nodes = callgraph.load_callgraph(order)
        assert nodes[UPDATE].stack == 400  # an ellipse (external) in component.cpp.ci
        assert nodes[UPDATE].callees == ["atan2", "remainder"]
        assert nodes["sin"].stack is None


def test_compiled_node_of_a_template_instance():
    nodes = graph()
    assert callgraph.compiled_node(nodes, S_IDEAL) == PREFIX + S_IDEAL
    assert callgraph.compiled_node(nodes, UPDATE) == UPDATE
    assert callgraph.compiled_node(nodes, "sin") is None  # external: no figure
    assert callgraph.compiled_node(nodes, "_ZN3acs4noneEv") is None


def test_deepest_path_of_the_library_frames():
    nodes = graph()
    depth, path, problems = callgraph.deepest(nodes, PREFIX + S_IDEAL, lambda s: (0, "external"))
    assert depth == 48 + 200 + 400  # step > actuate.part.0 > update (accept: 16 is shallower)
    assert [cost for _, cost, _ in path] == [48, 200, 400]  # the 0 B leaves add nothing
    assert problems == set()
    depth, _, _ = callgraph.deepest(nodes, PREFIX + S_CSM, lambda s: (0, "external"))
    assert depth == 64 + max(300, 400)  # step > update, not step > actuate (300)


def test_external_leaves_cost_what_leaf_cost_says():
    costs = {"atan2": 80, "remainder": 64, "sin": 708}
    depth, path, _ = callgraph.deepest(graph(), PREFIX + S_CSM, lambda s: (costs[s], "libm"))
    assert depth == 64 + 300 + 708  # now the actuate > sin branch is the deepest
    assert path[-1] == ("double sin(double)", 708, "libm")


def test_recursion_and_dynamic_frames_are_reported():
    text = ('node: { title: "f" label: "void f()\\nx.cpp:1:1\\n16 bytes (static)" }\n'
            'node: { title: "g" label: "void g()\\nx.cpp:2:1\\n32 bytes (dynamic,bounded)" }\n'
            'edge: { sourcename: "f" targetname: "g" }\n'
            'edge: { sourcename: "g" targetname: "f" }\n')
    depth, _, problems = callgraph.deepest(callgraph.load_callgraph([text]), "f",
                                           lambda s: (0, ""))
    assert depth == 16 + 32
    assert problems == {"recursion through void f()", "void g(): stack usage is dynamic,bounded"}


def test_externals_and_callers():
    nodes = graph()
    assert callgraph.externals_of(nodes, PREFIX + S_IDEAL) == ["atan2", "remainder"]
    assert callgraph.externals_of(nodes, PREFIX + S_CSM) == ["atan2", "remainder", "sin"]
    assert callgraph.callers_of(nodes, PREFIX + S_CSM, {"sin", "cos"}) == [
        "void acs::Component<Vehicle>::actuate(acs::Input) [with Vehicle = acs::CsmVehicle]"]


def test_code_of_a_call_tree():
    table = sizes.code_table(sizes.parse_nm(fixture_text("nm-fsw.txt")))
    # step 0x308 + actuate.part.0 0x144 (local) + accept 0x210 + update 0x1c0
    assert callgraph.tree_code_bytes(graph(), PREFIX + S_IDEAL, table) == (776 + 324 + 528 + 448, [])
    # step 0x100 + actuate 0x80 + update 0x1c0; sin is external (no code of ours)
    assert callgraph.tree_code_bytes(graph(), PREFIX + S_CSM, table) == (256 + 128 + 448, [])
    del table[(None, A_CSM)]
    assert callgraph.tree_code_bytes(graph(), PREFIX + S_CSM, table) == (256 + 448, [PREFIX + A_CSM])


def test_object_and_symbol_of_a_title():
    assert callgraph.object_of(PREFIX + S_IDEAL) == "component.cpp.obj"
    assert callgraph.symbol_of(PREFIX + S_IDEAL) == S_IDEAL
    assert callgraph.object_of(UPDATE) is None
