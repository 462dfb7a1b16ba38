#!/usr/bin/python3
# Writes ict-head.fp.json, the feature-point file of the ICT-FaceKit neutral head
# (generic_neutral_mesh.obj + vertex_indices.json, MIT licence, not part of this project), from
# its 68 landmarks and proportions of them. A by-hand trial of loading a real head:
#   examples/models/ict-head-fp.py ICT_DIR > ict-head.fp.json
#   sfae render --model ICT_DIR/generic_neutral_mesh.obj --fp ict-head.fp.json --out head.png
# Landmark numbering: the 68-point (iBUG) convention, 36-41 the subject's right eye (-x).
import json,math,sys
ICT = sys.argv[1] if len(sys.argv) > 1 else '/work/shared/reference/ict-head'
V=[];pg={};cur=None
for line in open(ICT + '/generic_neutral_mesh.obj'):
  if line.startswith('v '): V.append(tuple(map(float,line.split()[1:4])))
  elif line.startswith('usemtl'): cur=line.split()[1]
  elif line.startswith('f '):
    for t in line.split()[1:]:
      pg.setdefault(int(t.split('/')[0])-1,cur)
L=json.load(open(ICT + '/vertex_indices.json'))['idx_to_landmark_verts']
skin=[i for i in pg if pg[i] in ('M_Face','M_BackHead')]
def P(k): return V[L[k]]
def mid(a,b,t=0.5): return tuple(a[i]+(b[i]-a[i])*t for i in range(3))
def ray(x,y,r=0.35):
  # front-most skin vertex near (x, y): a ray along -z
  c=[i for i in skin if abs(V[i][0]-x)<r and abs(V[i][1]-y)<r]
  return max(c,key=lambda i:V[i][2])
fp={}
def put(name,v): fp[name]=v if isinstance(v,int) else {"position":[round(c,4) for c in v]}
lm={"2.1":8,"2.2":62,"2.3":66,"2.4":64,"2.5":60,"2.6":63,"2.7":61,"2.8":65,"2.9":67,
    "2.11":9,"2.12":7,"2.13":13,"2.14":3,
    "3.7":45,"3.11":42,"3.8":39,"3.12":36,
    "4.1":22,"4.2":21,"4.3":24,"4.4":19,"4.5":26,"4.6":17,
    "8.1":51,"8.2":57,"8.3":54,"8.4":48,"8.5":53,"8.6":49,"8.7":56,"8.8":58,"8.9":50,"8.10":52,
    "9.3":30,"9.15":33,"9.1":35,"9.2":31,"9.5":34,"9.4":32,"9.12":28}
for k,v in lm.items(): put(k,L[v])
# lids: mean of the two lid landmarks (positions, snapped)
put("3.1",mid(P(43),P(44))); put("3.3",mid(P(46),P(47)))
put("3.2",mid(P(37),P(38))); put("3.4",mid(P(40),P(41)))
# pupils: front-most vertex of each iris
for name,g in (("3.5","M_IrisLeft"),("3.6","M_IrisRight")):
  put(name,max((i for i in pg if pg[i]==g),key=lambda i:V[i][2]))
# chin boss, cheeks, cheek bones, nose bone: rays at proportions of the landmarks
put("2.10",ray(0,P(8)[1]+0.4*(P(57)[1]-P(8)[1])))
for s,c3,c8 in ((1,45,54),(-1,36,48)):
  put("5.1" if s>0 else "5.2",ray(P(c8)[0]+s*1.2,P(c8)[1]+0.3))
  put("5.3" if s>0 else "5.4",ray(P(c3)[0]-s*0.3,P(33)[1]+0.55*(P(c3)[1]-P(33)[1])))
  put("9.7" if s>0 else "9.6",ray(s*0.45,P(27)[1]))
  put("9.13" if s>0 else "9.14",ray(s*0.6,P(29)[1]))
# hairline by the rule of thirds (hairline-brow = brow-subnasale), skull top and back
browY=0.5*(P(19)[1]+P(24)[1])
hy=browY+(browY-P(33)[1])*0.9
put("11.1",ray(0,hy)); put("11.3",ray(P(26)[0]*0.8,hy-0.6)); put("11.2",ray(P(17)[0]*0.8,hy-0.6))
put("11.4",max(skin,key=lambda i:V[i][1]))
put("11.6",min((i for i in skin if abs(V[i][0])<0.5 and abs(V[i][1]-P(27)[1])<1.0),key=lambda i:V[i][2]))
# ears: skin sticking out beyond the head's side (|x| > 8.2 here), extremes and roots
for s in (1,-1):
  ear=[i for i in skin if s*V[i][0]>8.2 and -2<V[i][1]<5]
  top=max(ear,key=lambda i:V[i][1]); bot=min(ear,key=lambda i:V[i][1]); back=min(ear,key=lambda i:V[i][2])
  root=[i for i in skin if 7.4<s*V[i][0]<8.0]
  def near(p): return min(root,key=lambda i:math.dist(V[i],p))
  up=near((s*7.8,V[top][1]-0.3,V[top][2]+0.8)); low=near((s*7.8,V[bot][1]+0.3,V[bot][2]+0.6))
  n=lambda a,b: a if s>0 else b
  put(n("10.1","10.2"),top); put(n("10.3","10.4"),back); put(n("10.5","10.6"),bot)
  put(n("10.9","10.10"),up); put(n("10.8","10.7"),low)
j={"format":"sfae-feature-points","version":1,"mesh":"generic_neutral_mesh.obj","vertex_count":len(V),
   "_doc":"ICT-FaceKit neutral head (MIT licence, USC ICT). Feature points from its 68 landmarks (vertex_indices.json) where they match MPEG-4 points, the rest placed by hand-tuned proportions; 10.7/10.8 follow the odd = left pattern.",
   "feature_points":dict(sorted(fp.items(),key=lambda kv:[int(x) for x in kv[0].split('.')])),
   "parts":{"eyeball_l":["M_ScleraLeft","M_IrisLeft"],"eyeball_r":["M_ScleraRight","M_IrisRight"],
            "teeth":["M_Teeth","M_GumsTongue"],
            "drop":["M_EyeBlend","M_EyeOcclusion","M_LacrimalFluid","M_EyeLashes"]},
   "license":"ICT-FaceKit, MIT licence, Copyright (c) USC Institute for Creative Technologies"}
print(json.dumps(j,indent=1))
