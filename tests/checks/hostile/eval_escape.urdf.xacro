<?xml version="1.0"?>
<!-- issue 7: $(eval) reaches the real builtins through getattr passed to map, with the code in a
     property so that xacro's ")" does not end the $(...) early -->
<robot name="eval_escape" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="c" value="list(map(getattr, [getattr], ['_'+'_self_'+'_']))[0]"/>
  <link name="$(eval ${c})"/>
</robot>
