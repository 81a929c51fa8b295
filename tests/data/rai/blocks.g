# Test world (the constructs of manipulation-puzzles/p1 and SeGMan's files): the target obj, two
# blockers obj1 (manipulation-puzzles style) and obj2 (SeGMan style), four kinds of static obstacle.
# Expected: bounds +-1.05; agent r 0.15 at (-0.6, -0.7), centre limits x, y in [-1.2, 0.8];
# goal [0.5, 0.7] x [0.45, 0.75]; obstacles: 4 outer walls, wall1, post, pillar.
Include 'base.g'

egoJoint(world){ Q:[-0.2 -0.2 0.1] } # works
ego(egoJoint) {
    shape:ssCylinder, Q:[-0.4 -0.5 0], size:[.2 .15 .02], color:[0.96875 0.7421875 0.30859375], logical:{gripper}, limits: [-1 1 -1 1], sampleUniform:1,
    joint:transXY, contact: 1
}

goal (floor){ shape:ssBox, Q:<t(0.6 0.6 .0)>, size:[0.2 0.3 .1 .005], color:[1. .3 .3 0.9], contact:0, logical:{table} }
goal_visible (floor) 	{ shape:ssBox, Q:<t(0.6 0.6 0.1)>, size:[0.2 0.3 0.1 0.005], color:[1. .3 .3] }

obj(floor) {
    shape:ssBox, Q:[0.3 -0.5 .15], size:[.2 .2 .2 .02], logical={ object }  nomass:1, color:[0 0 1.0],
    joint:rigid, friction:.1  contact: 1
}

obj1(floor) {
    shape:ssBox, Q:[-0.5 0.3 .15], size:[0.6 0.2 .2 .02], logical={ object } nomass:1,  color:[1.0 1.0 1.0],
    joint:rigid, friction:.1  contact: 1
}

obj2Joint(world){ Q:[0.0 0.0 0.1] } # works
obj2(obj2Joint) { 
    type:ssBox size:[.2 .4 .2 .02] Q:"t(0.2 0.4 0)" color:[1 1 1],  logical={ object },
    joint:rigid, contact: 1
}

wall1 (world){ joint: rigid, shape:ssBox, Q:"t(0.0 -0.1 0.3)", size:[0.6 .1 0.6 .02], color:[0.6953 0.515625 .453125],contact: 1 }
post (world){ shape:ssBox, Q:<t(-0.6 0.0 0.2) d(90 0 0 1)>, size:[0.3 .1 .4 .01], contact:1 }
pillar (world) 	{  Q:[0.6, -0.2, 0.2, -1, 0, 0, 0], shape:ssCylinder, size:[0.4, 0.05, 0.01], color:[0.69, 0.51, 0.45], contact:1, mass:100, inertia:[0 0 0] }

goalLarge (world){ shape:ssBox, Q:<t(0.6 0.6 -0.01)>, size:[0.2 0.2 0.025, 0.01], color:[1. .3 .3]}

### camera

camera_gl(world){ Q:<t(0 0 20) d(180 0 0 1)> shape:camera width:600 height:600}
