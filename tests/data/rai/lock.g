# Test world after SeGMan's lock.g: a blocker objL of three rigidly joined boxes (a frame and two
# children), the target with a 7-number pose. Expected: objL at (-0.2, -0.4), parts at (0, 0),
# (0.4, 0.3), (0.4, 0.1) of sizes 0.2 x 0.8, 0.6 x 0.2, 0.2 x 0.2; obj at (-0.6, 0.6); agent at
# (0.6, -0.7); goal [0.6, 0.8] x [0.6, 0.8]; obstacles: the 4 outer walls.
Include: <base.g>

egoJoint(world){Q:[0 0 0.1]  }
ego(egoJoint) {
    shape:ssCylinder, Q:[0.6 -0.7 0], size:[.2 .15 .02], logical:{gripper}, limits: [-4 4 -4 4], sampleUniform:1,
    joint:transXY, contact: 1
}

goal (floor){ shape:ssBox, Q:"t(0.7 0.7 .0)", size:[0.2 0.2 .1 .005], color:[1. .3 .3 0.9], contact:0, logical:{table} }

obj (floor) 	{  Q:[-0.6, 0.6, 0.15, -1, 0, 0, 0], joint:rigid, shape:ssBox, size:[0.2, 0.2, 0.2, 0.02], color:[0, 0, 1], contact:1, mass:100, inertia:[0 0 0], logical:{ object } }

objLJoint(world){ Q:[0.0 0.0 0.1] } # works
objL(objLJoint) {
    shape:ssBox, Q:[-0.2 -0.4 .0], size:[.2 .8 .2 .02], logical={ object } nomass:1,  color:[1 1 1],
    joint:rigid, friction:.1  contact: 1
}
objL_s1(objL) {
    shape:ssBox, Q:[.4 0.3 0], size:[.6 0.2 .2 .02], logical={ object } nomass:1,  color:[1 1 1], friction:.1  contact: 1
}
objL_s2(objL) {
    shape:ssBox, Q:"0.4 0.1 0 1 0 0 0", size:[.2 .2 .2 .02], logical={ object } nomass:1,  color:[1 1 1], friction:.1  contact: 1
}
