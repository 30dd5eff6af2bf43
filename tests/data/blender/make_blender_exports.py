"""Makes tests/data/blender/cmu_131_01_ball_blender.fbx and .glb: a binary FBX and a GLB, as
Blender writes them, of the bundled CMU take's first 240 frames with a ball (a prop) that
rests, is carried in the right hand, then rests again; and cmu_131_01_ball_in_hand_blender.glb,
the same with the ball parented to the hand bone. The known constraints they hold are in
tests/io/blender_export_test.cpp.

Not run by the tests (Blender is not a dependency); run once, by hand, to remake the files:
  blender -b --factory-startup --python tests/data/blender/make_blender_exports.py

Blender 3.4 (Debian 12's). The BVH is imported in metres (one CMU unit is 1/0.45 inch), at
120 fps; for the FBX, the armature and the ball are baked on every frame (no curve
simplification) and written with Blender's default axes (Y up, -Z forward) and unit scale
(centimetres).
"""
import builtins
import os

import bpy
import mathutils
from io_anim_bvh import import_bvh

# Debian's Blender 3.4 runs Python 3.11, which no longer has open()'s "U" mode that its BVH
# importer asks for.
import_bvh.open = lambda path, mode="r", *a, **k: builtins.open(path, mode.replace("U", ""), *a, **k)

HERE = os.path.dirname(os.path.abspath(__file__))
TAKE = os.path.join(HERE, "..", "cmu_131_01_start_walk_stop.bvh")
OUT = os.path.join(HERE, "cmu_131_01_ball_blender.fbx")
FRAMES = 240  # BVH frames 0-239, Blender frames 1-240
GRAB, RELEASE = 80, 180  # BVH frames: carried from GRAB to RELEASE, both included
CMU_UNIT = 0.0254 / 0.45  # metres

scene = bpy.context.scene
for o in list(bpy.data.objects):
    bpy.data.objects.remove(o, do_unlink=True)
scene.render.fps = 120
scene.render.fps_base = 1.0
bpy.ops.import_anim.bvh(filepath=TAKE, global_scale=CMU_UNIT, frame_start=1,
                        use_fps_scale=False, update_scene_fps=False,
                        update_scene_duration=False, rotate_mode="NATIVE")
armature = bpy.context.object
scene.frame_start = 1
scene.frame_end = FRAMES
# The take's keys after frame 240 dropped (the glTF exporter writes a whole action).
for curve in armature.animation_data.action.fcurves:
    for point in reversed(curve.keyframe_points):
        if point.co.x > FRAMES:
            curve.keyframe_points.remove(point, fast=True)
    curve.update()

# The ball's pose in the right hand: 8 cm along the hand bone's own Y (its length axis) and
# 5 cm to its side, kept while carried.
hand = armature.pose.bones["rhand"]
grip = mathutils.Matrix.Translation((0.05, 0.08, 0.0))
carried = {}
for f in range(GRAB, RELEASE + 1):
    scene.frame_set(f + 1)
    carried[f] = armature.matrix_world @ hand.matrix @ grip

bpy.ops.mesh.primitive_uv_sphere_add(radius=0.11, segments=12, ring_count=6)
ball = bpy.context.object
ball.name = "Ball"
ball.rotation_mode = "XYZ"
previous = None
for f in range(FRAMES):
    m = carried[min(max(f, GRAB), RELEASE)]
    ball.location = m.to_translation()
    ball.rotation_euler = (m.to_euler("XYZ", previous) if previous else m.to_euler("XYZ"))
    previous = ball.rotation_euler.copy()
    ball.keyframe_insert("location", frame=f + 1)
    ball.keyframe_insert("rotation_euler", frame=f + 1)

bpy.ops.export_scene.fbx(filepath=OUT, use_selection=False,
                         object_types={"ARMATURE", "MESH"}, add_leaf_bones=False,
                         bake_anim=True, bake_anim_use_all_bones=True,
                         bake_anim_use_nla_strips=False, bake_anim_use_all_actions=False,
                         bake_anim_force_startend_keying=True, bake_anim_step=1.0,
                         bake_anim_simplify_factor=0.0)
print("wrote", OUT, os.path.getsize(OUT), "bytes")

# The same with Blender's default of one animation stack per action: three stacks, the
# armature's action, the ball's, and the ball's action applied to the armature object (its
# bones frozen), which a reader must not take for the take.
ALL = os.path.join(HERE, "cmu_131_01_ball_all_actions_blender.fbx")
bpy.ops.export_scene.fbx(filepath=ALL, use_selection=False,
                         object_types={"ARMATURE", "MESH"}, add_leaf_bones=False,
                         bake_anim=True, bake_anim_simplify_factor=0.0)
print("wrote", ALL, os.path.getsize(ALL), "bytes")

# The same scene as glTF binary, by Blender's glTF exporter, keys sampled on every frame (a
# scale that never changes is written as one key).
GLB = os.path.join(HERE, "cmu_131_01_ball_blender.glb")
bpy.ops.export_scene.gltf(filepath=GLB, export_format="GLB", export_animations=True,
                          export_frame_range=True, export_force_sampling=True)
print("wrote", GLB, os.path.getsize(GLB), "bytes")

# The same ball parented to the hand bone, keyed in the bone's frame so that its world motion
# stays the same: in the glTF, the ball's node is a child of rhand's.
HELD = os.path.join(HERE, "cmu_131_01_ball_in_hand_blender.glb")
ball.animation_data_clear()
ball.parent = armature
ball.parent_type = "BONE"
ball.parent_bone = "rhand"
for f in range(FRAMES):
    scene.frame_set(f + 1)
    ball.matrix_world = carried[min(max(f, GRAB), RELEASE)]
    ball.keyframe_insert("location", frame=f + 1)
    ball.keyframe_insert("rotation_euler", frame=f + 1)
bpy.ops.export_scene.gltf(filepath=HELD, export_format="GLB", export_animations=True,
                          export_frame_range=True, export_force_sampling=True)
print("wrote", HELD, os.path.getsize(HELD), "bytes")
