# A 2 x 2 m floor with 0.1 m outer walls, like base-walls-min.g of the published puzzles (smaller).
world { X:[0 0 .1] }

#thick radius floor and walls

floor (world){ shape:ssBox, Q:[0 0 -0.05], size:[2.1 2.1 .1 .04], color:[0.7686 0.6863 .6471], contact: 1 friction:10, logical:{table} }

outwall_right (world){ shape:ssBox, Q:[0 -1. 0.2], size:[2.1 .1 0.4 .04], color:[0.6953 0.515625 .453125], contact: 1 }
outwall_back (world){ shape:ssBox, Q:[1. 0 0.2], size:[.1 2.1 0.4 .04], color:[0.6953 0.515625 .453125], contact: 1 }
outwall_left (world){ shape:ssBox, Q:[0 1. 0.2], size:[2.1 .1 0.4 .04], color:[0.6953 0.515625 .453125], contact: 1 }
outwall_front (world){ shape:ssBox, Q:[-1. 0 0.2], size:[.1 2.1 0.4 .04] , color:[0.6953 0.515625 .453125], contact: 1 }

sub-goal1 (floor){ shape:ssBox, Q:<t(-0.3 -0.3 .0)>, size:[0.1 0.1 .1 .005], color:[0.3 .3 .3 0.9], contact:0, logical:{table} }
